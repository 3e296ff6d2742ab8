#!/usr/bin/python3
"""Plot a finite-element record against the exact engine's (docs/fe-engine.md).

    tools/plot_fe_vs_exact.py EXACT.json FE.json --out FIG.png [--wheel 1]
                              [--window T0,T1]

EXACT.json and FE.json are railid-dataset/1 files of the same record
(`identify simulate` with --engine exact and --engine fe, the same
parameters, irregularity, --x0, --rate and --duration). Three panels:
  1. the contact force F_i of one wheel [kN] from both engines overlaid,
     versus time t = n / sample_rate [s] over the window (default: the whole
     record);
  2. their difference FE - exact [kN] on its own panel and scale;
  3. the one-sided PSDs [N^2/Hz] of both dynamic forces (mean removed) and of
     the difference, log-log, by Welch's method (Hann window, 50 % overlap,
     segments of the largest power of two not above n/8, at most 4096).
The title gives rms(FE - exact) / rms(exact dynamic) for every wheel.

The PNG is written atomically. Exit codes: 0 success, 2 bad input (unreadable
or malformed file, records that do not match, bad option), 3 failure while
drawing or writing.
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_output import load_json  # noqa: E402

FORMAT = "railid-dataset/1"
PROG = "plot_fe_vs_exact"


class BadInput(Exception):
    """A problem with an input file or the options (exit code 2)."""


def load(path):
    try:
        doc = load_json(path, FORMAT)
    except ValueError as e:
        raise BadInput(str(e))
    record = doc.get("record")
    if not isinstance(record, dict):
        raise BadInput(f"{path}: /record: missing")
    fs = record.get("sample_rate")
    forces = record.get("contact_force")
    if not isinstance(fs, (int, float)) or isinstance(fs, bool) or fs <= 0:
        raise BadInput(f"{path}: /record/sample_rate: expected a positive number")
    if (not isinstance(forces, list) or len(forces) != 4 or
            any(not isinstance(c, list) or len(c) < 16 for c in forces)):
        raise BadInput(f"{path}: /record/contact_force: expected 4 channels of >= 16 samples")
    try:
        channels = np.array(forces, dtype=float)
    except (TypeError, ValueError):
        raise BadInput(f"{path}: /record/contact_force: expected numbers")
    if not np.all(np.isfinite(channels)):
        raise BadInput(f"{path}: /record/contact_force: non-finite values")
    return float(fs), float(record.get("x0", 0.0)), channels, doc.get("description", "")


def welch(x, fs):
    n = len(x)
    seg = 1 << int(math.floor(math.log2(max(8, n // 8))))
    seg = max(8, min(seg, 4096, n))
    w = np.hanning(seg)
    step = seg // 2
    acc = np.zeros(seg // 2 + 1)
    count = 0
    for start in range(0, n - seg + 1, step):
        block = x[start:start + seg]
        block = (block - block.mean()) * w
        spec = np.abs(np.fft.rfft(block)) ** 2
        acc += spec
        count += 1
    psd = acc / (count * fs * (w ** 2).sum())
    psd[1:-1] *= 2.0
    return np.fft.rfftfreq(seg, 1.0 / fs), psd


def main(argv):
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    parser.add_argument("exact")
    parser.add_argument("fe")
    parser.add_argument("--out", required=True)
    parser.add_argument("--wheel", type=int, default=1)
    parser.add_argument("--window", default="")
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    try:
        if args.wheel not in (1, 2, 3, 4):
            raise BadInput("--wheel: expected 1, 2, 3 or 4")
        fs, x0, exact, _ = load(args.exact)
        fs_fe, x0_fe, fe, _ = load(args.fe)
        if fs != fs_fe or x0 != x0_fe or exact.shape != fe.shape:
            raise BadInput("the two records differ in sample rate, x0 or length; "
                           "make them with the same --rate, --x0 and --duration")
        t = np.arange(exact.shape[1]) / fs
        lo, hi = t[0], t[-1]
        if args.window:
            try:
                lo, hi = (float(v) for v in args.window.split(","))
            except ValueError:
                raise BadInput("--window: expected T0,T1 in s")
            if not lo < hi:
                raise BadInput("--window: expected T0 < T1")
    except BadInput as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        rel = []
        for i in range(4):
            dyn = exact[i] - exact[i].mean()
            rel.append(np.sqrt(np.mean((fe[i] - exact[i]) ** 2) / np.mean(dyn ** 2)))
        i = args.wheel - 1
        sel = (t >= lo) & (t <= hi)
        fig, (a1, a3, a2) = plt.subplots(
            3, 1, figsize=(8, 9), gridspec_kw={"height_ratios": [3, 2, 3]})
        a1.plot(t[sel], exact[i][sel] / 1e3, lw=1.2, label="exact engine")
        a1.plot(t[sel], fe[i][sel] / 1e3, lw=0.8, ls="--", label="finite elements")
        a1.set_xlabel("t [s]")
        a1.set_ylabel(f"F{args.wheel} [kN]")
        a1.set_title(f"wheel {args.wheel}: contact force, both engines overlaid",
                     fontsize=9)
        a1.legend(loc="upper right", fontsize=8)
        a1.grid(True, lw=0.3)
        # The difference on its own panel and scale: drawn over the forces it
        # would be either invisible or misread as a force.
        diff = (fe[i][sel] - exact[i][sel]) / 1e3
        a3.plot(t[sel], diff, color="C3", lw=0.7)
        a3.axhline(0.0, color="k", lw=0.5)
        a3.set_xlabel("t [s]")
        a3.set_ylabel("FE - exact [kN]")
        a3.set_title(f"difference: rms {np.sqrt(np.mean(diff ** 2)):.3g} kN = "
                     f"{100 * rel[i]:.2f} % of the exact dynamic force's rms",
                     fontsize=9)
        a3.grid(True, lw=0.3)
        for series, label in ((exact[i], "exact"), (fe[i], "finite elements"),
                              (fe[i] - exact[i], "FE - exact")):
            f, p = welch(series, fs)
            a2.loglog(f[1:], p[1:], lw=0.9, label=label)
        a2.set_xlabel("f [Hz]")
        a2.set_ylabel("PSD [N$^2$/Hz]")
        a2.set_title("one-sided PSDs (Welch, Hann, 50 % overlap)", fontsize=9)
        a2.legend(fontsize=8)
        a2.grid(True, which="both", lw=0.3)
        fig.suptitle("rms(FE - exact) / rms(exact dynamic):\n" +
                     ", ".join(f"wheel {k + 1} {100 * r:.2f} %" for k, r in enumerate(rel)),
                     fontsize=9)
        fig.tight_layout()
        folder = os.path.dirname(os.path.abspath(args.out))
        fd, tmp = tempfile.mkstemp(suffix=".png", dir=folder)
        os.close(fd)
        try:
            fig.savefig(tmp, dpi=72)
            mask = os.umask(0)
            os.umask(mask)
            os.chmod(tmp, 0o666 & ~mask)
            os.replace(tmp, args.out)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
    except Exception as e:  # drawing or writing
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
