# SPDX-License-Identifier: MIT
"""Writing a set of figures all or nothing, shared by the tools/plot_*.py scripts."""

import os
import tempfile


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
