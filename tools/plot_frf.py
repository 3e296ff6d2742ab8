#!/usr/bin/python3
"""Plot the frequency responses of `identify frf` (docs/forced-response.md).

    tools/plot_frf.py FRF.json --out FIG.png

Reads a railid-frf/1 file and draws, against the frequency f [Hz] (log axis
when the grid spans more than a decade):
  1. |H_F,i|, the contact force of each wheel per metre of a harmonic rail
     irregularity [N/m], log y;
  2. |H_z,i|, the rail deflection under each wheel per metre [m/m], log y
     (no phase panel: relative to r at the carbody centre it is dominated by
     each wheel's delay L_i / v, which the file does not give);
  3. |H_a|, the carbody-centre acceleration per metre [(m/s^2)/m], log y.
The wheelbase filter's notches, where the wheels of one bogie see the
irregularity in antiphase, sit at f = v k / (L_i - L_j) for odd k; the title
gives the speed v.

The PNG is written atomically. Exit codes: 0 success, 2 bad input, 3 failure
while drawing or writing.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_output import load_json, wrap, write_all  # noqa: E402

FORMAT = "railid-frf/1"
PROG = "plot_frf"


class BadInput(Exception):
    """A problem with the input file or the options (exit code 2)."""


def complex_array(value, where, shape):
    try:
        a = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise BadInput(f"{where}: expected numbers [re, im]")
    if a.shape != shape + (2,) or not np.all(np.isfinite(a)):
        raise BadInput(f"{where}: expected finite [re, im] pairs of shape {list(shape)}")
    return a[..., 0] + 1j * a[..., 1]


def load(path):
    try:
        doc = load_json(path, FORMAT)
    except ValueError as e:
        raise BadInput(str(e))
    try:
        f = np.array(doc["frequency_hz"], dtype=float)
        v = float(doc["v"])
    except (KeyError, TypeError, ValueError):
        raise BadInput(f"{path}: /frequency_hz, /v: expected numbers")
    if f.ndim != 1 or len(f) < 1 or not np.all(f > 0):
        raise BadInput(f"{path}: /frequency_hz: expected frequencies > 0 Hz")
    n = len(f)
    force = complex_array(doc.get("contact_force"), f"{path}: /contact_force", (n, 4))
    rail = complex_array(doc.get("rail_deflection"), f"{path}: /rail_deflection", (n, 4))
    acc = complex_array(doc.get("carbody_acceleration"),
                        f"{path}: /carbody_acceleration", (n,))
    return f, v, force, rail, acc


def draw(plt, f, v, force, rail, acc, title):
    order = np.argsort(f)
    f, force, rail, acc = f[order], force[order], rail[order], acc[order]
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(8, 9), sharex=True,
                                     gridspec_kw={"height_ratios": [3, 2, 2]})
    log_x = len(f) > 1 and f[-1] / f[0] > 10.0
    style = dict(marker="o", ms=3) if len(f) < 20 else {}
    for i in range(4):
        a1.plot(f, np.abs(force[:, i]), lw=1.0, label=f"wheel {i + 1}", **style)
        a2.plot(f, np.abs(rail[:, i]), lw=1.0, **style)
    a3.plot(f, np.abs(acc), lw=1.0, color="C4", **style)
    a1.set_yscale("log")
    a3.set_yscale("log")
    a1.set_ylabel("|H$_F$| [N/m]\n(contact force per m of r)")
    a2.set_yscale("log")
    a2.set_ylabel("|H$_z$| [m/m]\n(rail deflection under the wheel)")
    a3.set_ylabel("|H$_a$| [(m/s$^2$)/m]\n(carbody centre)")
    a3.set_xlabel("frequency f [Hz]")
    for ax in (a1, a2, a3):
        if log_x:
            ax.set_xscale("log")
        ax.grid(True, which="both", lw=0.3)
    a1.legend(fontsize=8, ncol=4)
    fig.suptitle(wrap(f"{title}\nexact frequency responses to r(x) = Re e$^{{i\\kappa x}}$, "
                      f"$\\kappa$ = 2$\\pi$f/v, v = {v:g} m/s; {len(f)} frequencies "
                      f"{f[0]:g}-{f[-1]:g} Hz", 90), fontsize=9)
    fig.tight_layout()
    return fig


def main(argv):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    parser.add_argument("frf", help="railid-frf/1 file (identify frf)")
    parser.add_argument("--out", required=True, help="the PNG to write")
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    try:
        f, v, force, rail, acc = load(args.frf)
        if os.path.exists(args.out) and os.path.samefile(args.out, args.frf):
            raise BadInput(f"--out: {args.out} is the input file: refusing to overwrite it")
    except BadInput as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        folder = os.path.dirname(os.path.abspath(args.out))
        title = os.path.basename(args.frf)
        write_all([(os.path.basename(args.out),
                    lambda: draw(plt, f, v, force, rail, acc, title))], plt, folder,
                  prefix=".plot_frf_")
    except Exception as e:  # drawing or writing
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
