#!/usr/bin/python3
"""Plot the result of `identify profile` (docs/profiles.md).

    tools/plot_profile.py PROFILE.json --out DIR [--support SUPPORT.json]

Reads a railid-line-profile/1 result and writes DIR/profile.png: one panel
per free parameter, its estimate at each window's centre (carbody-centre
position [m]) with the 95 % interval as a band, on a y range of at least
+-5 % of the median (so that variation inside the uncertainty does not look
like a change of the track; the panel says which it is), and underneath the fit
quality, the largest time-domain nrmse of the four wheels per window (log
scale; windows rerun by the global fallback are ringed). Windows with bad
data (or a failed fit) are shaded grey over their extent. With --support, a
railid-fe-support/1 file with continuous support (the FE engine's s(x),
k(x) that made a synthetic record) is drawn dashed as the truth; its
absent values take the "default" block's, else the values the profile's
first window started from (the dataset's).

Nothing is written unless the inputs are valid; the PNG is drawn into a
temporary file in DIR and renamed into place (DIR is created when missing).
Exit codes: 0 success, 2 bad input, 3 failure while drawing or writing.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_output import write_all  # noqa: E402

FORMAT = "railid-line-profile/1"
SUPPORT_FORMAT = "railid-fe-support/1"
PROG = "plot_profile"
UNITS = {"s": "N/m²", "k": "N s/m²", "sH": "N/m", "kH": "N s/m"}


def fail(message, code=2):
    print(f"{PROG}: error: {message}", file=sys.stderr)
    sys.exit(code)


def load(path, expected):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")
    if not isinstance(data, dict) or data.get("format") != expected:
        fail(f"{path}: expected a {expected} file")
    return data


def truth_steps(support, name, default, x_lo, x_hi):
    """(x, value) of a piecewise-constant support value for a step plot."""
    base = support.get("default", {}).get(name, default)
    segments = sorted(support.get("segments", []), key=lambda s: s["x_start"])
    xs, ys, end = [x_lo], [base], -math.inf
    for seg in segments:
        if seg["x_start"] > end and end > -math.inf:
            xs.append(end)
            ys.append(base)
        xs.append(seg["x_start"])
        ys.append(seg.get(name, base))
        end = seg["x_end"]
    if end > -math.inf:
        xs.append(end)
        ys.append(base)
    xs.append(x_hi)
    ys.append(ys[-1])
    return xs, ys


# The y range shows at least +-MIN_HALF_SPAN of the median estimate, so that
# a variation far inside the uncertainty (or a noise-free record's round-off)
# does not fill the panel as if it were a change of the track.
MIN_HALF_SPAN = 0.05


def frame_variation(ax, est, lo, hi):
    """Sets the y range to the estimates and their 95 % band, at least
    +-MIN_HALF_SPAN of the median, and writes in the panel whether the
    variation along the line exceeds the typical interval."""
    import numpy as np
    est = np.asarray(est, dtype=float)
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    finite = est[np.isfinite(est)]
    if finite.size == 0:
        return
    median = float(np.median(finite))
    values = np.concatenate([finite, lo[np.isfinite(lo)], hi[np.isfinite(hi)]])
    top, bottom = float(values.max()), float(values.min())
    half = MIN_HALF_SPAN * abs(median)
    if half > 0 and top - bottom < 2 * half:
        centre = 0.5 * (top + bottom)
        bottom, top = centre - half, centre + half
    pad = 0.05 * (top - bottom)
    ax.set_ylim(bottom - pad, top + pad)
    spread = float(finite.max() - finite.min())
    widths = (hi - lo)[np.isfinite(hi - lo)]
    if median == 0:
        return
    text = f"range of the estimates {100 * spread / abs(median):.3g} % of the median"
    if widths.size:
        band = float(np.median(widths))
        text += (f", median 95 % interval {100 * band / abs(median):.3g} %: "
                 + ("variation inside the uncertainty" if spread <= band
                    else "variation larger than the uncertainty"))
    ax.text(0.01, 0.03, text, transform=ax.transAxes, fontsize=7, color="0.3")


def main():
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    parser.add_argument("profile")
    parser.add_argument("--out", required=True, help="folder for profile.png")
    parser.add_argument("--support", help="railid-fe-support/1 truth")
    args = parser.parse_args()
    profile = load(args.profile, FORMAT)
    support = load(args.support, SUPPORT_FORMAT) if args.support else None
    if support is not None and support.get("type") != "continuous":
        fail(f"{args.support}: only a continuous support has s(x), k(x)")
    windows = profile.get("windows")
    names = profile.get("options", {}).get("free")
    if not isinstance(windows, list) or not windows or not names:
        fail(f"{args.profile}: no windows or no free parameters")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def centre(w):
        return 0.5 * (w["x_start"] + w["x_end"])

    ok = [w for w in windows if w.get("status") == "ok"]
    bad = [w for w in windows if w.get("status") != "ok"]
    x_lo = min(w["x_start"] for w in windows)
    x_hi = max(w["x_end"] for w in windows)

    def draw():
        fig, axes = plt.subplots(len(names) + 1, 1, sharex=True,
                                 figsize=(9, 2.1 * (len(names) + 1) + 0.6))
        for ax, name in zip(axes, names):
            xs = [centre(w) for w in ok]
            est = [w["estimates"][name] for w in ok]
            lo = [w["ci95"][name][0] if w["ci95"][name][0] is not None
                  else float("nan") for w in ok]
            hi = [w["ci95"][name][1] if w["ci95"][name][1] is not None
                  else float("nan") for w in ok]
            ax.fill_between(xs, lo, hi, color="C0", alpha=0.25, lw=0,
                            label="95 % interval")
            ax.plot(xs, est, "o-", color="C0", ms=3, lw=1, label="estimate")
            if support is not None:
                tx, ty = truth_steps(support, name, windows[0]["start"][name],
                                     x_lo, x_hi)
                ax.step(tx, ty, where="post", ls="--", color="k", lw=1,
                        label="truth")
            for w in bad:
                ax.axvspan(w["x_start"], w["x_end"], color="0.85", lw=0)
            ax.set_ylabel(f"{name} [{UNITS.get(name, 'SI')}]")
            ax.grid(alpha=0.3)
            frame_variation(ax, est, lo, hi)
        axes[0].legend(loc="lower right", fontsize=8)
        q = axes[-1]
        xs = [centre(w) for w in ok]
        worst = [max(w["fit_quality"]["nrmse"]) for w in ok]
        q.semilogy(xs, worst, "s-", color="C2", ms=3, lw=1)
        fb = [(centre(w), max(w["fit_quality"]["nrmse"])) for w in ok
              if w.get("fallback")]
        if fb:
            q.plot(*zip(*fb), "o", mfc="none", mec="C3", ms=8,
                   label="global fallback")
            q.legend(loc="upper right", fontsize=8)
        for w in bad:
            q.axvspan(w["x_start"], w["x_end"], color="0.85", lw=0)
        q.set_ylabel("max nrmse [-]")
        q.set_xlabel("carbody-centre position, window centre [m]")
        q.grid(alpha=0.3, which="both")
        opts = profile["options"]
        fig.suptitle(f"line profile: {opts['window_m']:g} m windows every "
                     f"{opts['step_m']:g} m ({len(ok)} fitted, {len(bad)} bad)",
                     fontsize=10)
        fig.tight_layout()
        return fig

    try:
        write_all([("profile.png", draw)], plt, args.out)
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"drawing or writing {args.out}/profile.png: {e}", 3)


if __name__ == "__main__":
    main()
