#!/usr/bin/python3
"""Root locus of the hybrid vehicle-track system.

Reads a railid-stability/1 file (identify stability) or a railid-modes/1 file
(identify modes) and draws the eigenfrequencies in the w plane: Re w [1/s]
against the damped frequency Im w / 2 pi [Hz], coloured by speed, with the
rightmost pinch point sigma_p and lines of constant damping ratio. A
stability file's critical speed (where the least-damped mode reaches Re w =
0) marks that mode at v_cr with a star, and the title gives it (or says that
no mode reaches Re w = 0 on the grid).

    tools/plot_roots.py stability.json roots.png
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    try:
        with open(argv[1]) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write(f"plot_roots: {argv[1]}: {e}\n")
        return 2
    if data.get("format") == "railid-stability/1":
        points = data["points"]
    elif data.get("format") == "railid-modes/1":
        points = [dict(data, v=data.get("v", 0.0))]
    else:
        sys.stderr.write(f"plot_roots: {argv[1]}: not a railid-stability/1 or railid-modes/1 file\n")
        return 2

    fig, ax = plt.subplots(figsize=(8, 6))
    speeds = [p["v"] for p in points]
    vmin, vmax = min(speeds), max(speeds)
    cmap = plt.get_cmap("viridis")
    fmax = 0.0
    all_re = [0.0]
    for p in points:
        colour = cmap(0.0 if vmax == vmin else (p["v"] - vmin) / (vmax - vmin))
        re = [m["w"][0] for m in p["modes"]]
        hz = [m["w"][1] / (2 * math.pi) for m in p["modes"]]
        fmax = max([fmax] + hz)
        all_re += re
        ax.scatter(re, hz, s=14, color=colour, label=f"v = {p['v']:g} m/s" if len(points) <= 8 else None)
    pinch = points[-1].get("pinch_abscissa")
    if pinch is not None:
        all_re.append(pinch)
        ax.axvline(pinch, color="tab:red", lw=0.8, ls="--", label="rightmost pinch point $\\sigma_p$")
    ax.axvline(0.0, color="k", lw=0.8)
    critical = data.get("critical_speed")
    if critical is not None:
        # The critical mode at v_cr itself (on Re w = 0), as the stability
        # file gives it.
        mode = data.get("critical_mode") or {}
        w = mode.get("w")
        if w is not None:
            hz = w[1] / (2 * math.pi)
            name = mode.get("name", "")
            all_re.append(w[0])
            ax.scatter([w[0]], [hz], s=160, marker="*", color="tab:red", zorder=5,
                       label=f"critical speed v$_{{cr}}$ = {critical:.4g} m/s"
                       + (f": {name}" if name else ""))
            ax.annotate(f"v$_{{cr}}$ = {critical:.4g} m/s\n{name}, {hz:.4g} Hz",
                        (w[0], hz), xytext=(-10, 10), textcoords="offset points",
                        fontsize=8, color="tab:red", ha="right")
    for zeta in (0.05, 0.1, 0.2, 0.5):
        hz = [0.0, max(fmax, 1.0) * 1.05]
        ax.plot([-2 * math.pi * f * zeta / math.sqrt(1 - zeta * zeta) for f in hz], hz,
                color="0.7", lw=0.6)
        x = -2 * math.pi * hz[1] * zeta / math.sqrt(1 - zeta * zeta)
        if x > min(all_re):
            ax.annotate(f"$\\zeta$={zeta:g}", (x, hz[1]), fontsize=7, color="0.5")
    span = max(all_re) - min(all_re) or 1.0
    ax.set_xlim(min(all_re) - 0.08 * span, max(all_re) + 0.08 * span)
    ax.set_ylim(-0.02 * max(fmax, 1.0), 1.08 * max(fmax, 1.0))
    if len(points) > 8:
        sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(vmin, vmax))
        fig.colorbar(sm, ax=ax, label="speed v [m/s]")
    ax.legend(fontsize=8, loc="lower left")
    ax.set_xlabel("Re w [1/s]  (e$^{wt}$; unstable for Re w > 0)")
    ax.set_ylabel("damped frequency Im w / 2$\\pi$ [Hz]")
    subtitle = ""
    if data.get("format") == "railid-stability/1":
        subtitle = (f"\ncritical speed {critical:.4g} m/s" if critical is not None else
                    f"\nno mode reaches Re w = 0 for v in [{vmin:g}, {vmax:g}] m/s")
    ax.set_title("railid: eigenfrequencies of the vehicle-track system" + subtitle,
                 fontsize=10)
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=130)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
