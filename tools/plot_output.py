# SPDX-License-Identifier: MIT
"""Writing a set of figures all or nothing, shared by the tools/plot_*.py scripts."""

import json
import os
import tempfile
import textwrap


def load_json(path, fmt):
    """The JSON object in `path` whose "format" is `fmt`; ValueError naming
    the path and what is wrong otherwise."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        raise ValueError(f"{path}: {e}")
    if not isinstance(doc, dict) or doc.get("format") != fmt:
        raise ValueError(f"{path}: /format: expected \"{fmt}\"")
    return doc


def no_data(ax, text):
    """An empty panel that says why it is empty."""
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes,
            fontsize=11, color="0.4", wrap=True)
    ax.set_xticks([])
    ax.set_yticks([])


def wrap(text, width=80):
    """`text` broken into lines of at most `width` characters (existing line
    breaks kept), so that a long title fits its figure instead of running
    off both edges."""
    return "\n".join(textwrap.fill(line, width) if line else line
                     for line in str(text).split("\n"))


def write_all(figures, plt, folder, prefix=".plot_"):
    """Draws each (name, draw) figure into a temporary file in `folder`, then
    renames them all, so that a failure leaves no partial set of PNGs."""
    os.makedirs(folder, exist_ok=True)
    umask = os.umask(0)
    os.umask(umask)
    temps = []
    try:
        for name, draw in figures:
            fig = draw()
            fd, temp = tempfile.mkstemp(prefix=prefix, suffix=".png", dir=folder)
            temps.append((temp, name))
            with os.fdopen(fd, "wb") as f:
                fig.savefig(f, format="png", dpi=110)
                f.flush()
                os.fsync(f.fileno())
            plt.close(fig)
            os.chmod(temp, 0o666 & ~umask)  # mkstemp creates 0600
        for temp, name in temps:
            os.replace(temp, os.path.join(folder, name))
        temps = []
    finally:
        for temp, _ in temps:
            if os.path.exists(temp):
                os.unlink(temp)
