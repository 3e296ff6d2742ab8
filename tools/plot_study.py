#!/usr/bin/python3
"""Plot the result of `identify sweep` or `identify tune` (docs/design.md).

    tools/plot_study.py RESULT.json --out DIR

railid-sweep/1 (2-D grid): one contour map per quantity,
  sweep_<role>_<index>_<name>.png, filled contours of the quantity over the
  two swept variables, the infeasible region (some constraint violated, or a
  point not evaluable) hatched and greyed so the feasible region stands out,
  the best feasible grid point marked; a 1-D grid gives line plots with the
  infeasible stretches shaded.
railid-tune/1: convergence.png, the objective of every evaluation (feasible
  and infeasible marked apart) and the best feasible value so far versus the
  evaluation number; variables.png, each variable versus the evaluation
  number with its optimum.

Nothing is written unless the input is valid; figures are drawn into
temporary files in DIR and renamed into place. Exit codes: 0 success, 2 bad
input, 3 failure while drawing or writing.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_output import wrap, write_all  # noqa: E402

PROG = "plot_study"
SWEEP_FORMAT = "railid-sweep/1"
TUNE_FORMAT = "railid-tune/1"


class BadInput(Exception):
    """A problem with the input file or the options (exit code 2)."""


def value(x):
    """JSON number -> float; null and "none in range" -> nan."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return math.nan
    return float(x)


def member(obj, key, where):
    if not isinstance(obj, dict) or key not in obj:
        raise BadInput(f"{where}/{key}: missing key \"{key}\"")
    return obj[key]


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as e:
        raise BadInput(f"cannot read the file: {e.strerror}")
    except ValueError as e:
        raise BadInput(f"not a JSON document: {e}")
    fmt = member(data, "format", "")
    if fmt not in (SWEEP_FORMAT, TUNE_FORMAT):
        raise BadInput(f"/format: {json.dumps(fmt)[:40]}: expected \"{SWEEP_FORMAT}\" "
                       f"or \"{TUNE_FORMAT}\"")
    if fmt == SWEEP_FORMAT:
        axes = member(data, "axes", "")
        if not isinstance(axes, list) or len(axes) not in (1, 2):
            raise BadInput("/axes: expected one or two axes")
        n = 1
        for i, a in enumerate(axes):
            vals = member(a, "values", f"/axes/{i}")
            if not isinstance(vals, list) or len(vals) < 2:
                raise BadInput(f"/axes/{i}/values: expected at least 2 numbers")
            n *= len(vals)
        for key in ("feasible", "ok", "objective"):
            if len(member(data, key, "")) != n:
                raise BadInput(f"/{key}: expected {n} entries (the grid)")
        for i, q in enumerate(member(data, "quantities", "")):
            if len(member(q, "values", f"/quantities/{i}")) != n:
                raise BadInput(f"/quantities/{i}/values: expected {n} entries")
    else:
        h = member(data, "history", "")
        n = len(member(h, "objective", "/history"))
        for key in ("x", "feasible"):
            if len(member(h, key, "/history")) != n:
                raise BadInput(f"/history/{key}: expected {n} entries")
        member(data, "variables", "")
    return data


def label(axis):
    return f"{axis['variable']} [{axis.get('unit', '')}]"


def log_axis(d, axis):
    """True when the swept variable is searched on a log scale."""
    for v in d.get("variables", []):
        if v.get("name") == axis["variable"]:
            return v.get("scale") == "log"
    return False


# The unit of each design quantity, as in src/railid/design/quantity_table.cc
# (the sweep and tune files name the quantities but not their units).
QUANTITY_UNITS = {"min_damping_ratio": "-", "critical_speed": "m/s",
                  "wheel_force_rms": "N", "wheel_force_max_rms": "N",
                  "carbody_acceleration_rms": "m/s$^2$",
                  "static_suspension_deflection": "m"}


def quantity_label(name):
    """"wheel_force_rms [N]"; modal frequencies "<mode>_hz [Hz]"."""
    unit = QUANTITY_UNITS.get(name, "Hz" if name.endswith("_hz") else None)
    return f"{name} [{unit}]" if unit else name


def sweep_figures(plt, d, title):
    import numpy as np

    axes = d["axes"]
    bad = np.array([not (f and o) for f, o in zip(d["feasible"], d["ok"])])
    best = d.get("best")
    figures = []
    for i, q in enumerate(d["quantities"]):
        vals = np.array([value(x) for x in q["values"]])
        name = f"sweep_{q['role']}_{i}_{q['name']}.png"

        def draw(q=q, vals=vals):
            fig, ax = plt.subplots(figsize=(6.4, 5.0))
            bounds = [b for b in (q.get("min"), q.get("max")) if b is not None]
            if len(axes) == 2:
                x = np.array(axes[0]["values"])
                y = np.array(axes[1]["values"])
                z = vals.reshape(len(x), len(y)).T  # rows: axis 1
                mask = bad.reshape(len(x), len(y)).T
                zm = np.ma.masked_invalid(z)
                if zm.count() > 1 and np.ptp(zm.compressed()) > 0:
                    cs = ax.contourf(x, y, zm, levels=20, cmap="viridis")
                    fig.colorbar(cs, ax=ax, label=quantity_label(q["name"]))
                    for b in bounds:
                        if zm.min() < b < zm.max():
                            ax.contour(x, y, zm, levels=[b], colors="red",
                                       linewidths=1.5)
                if mask.any():
                    ax.contourf(x, y, mask.astype(float), levels=[0.5, 1.5],
                                colors="white", alpha=0.55, hatches=["//"])
                if best is not None and best.get("feasible"):
                    k = best["index"]
                    ax.plot(x[k // len(y)], y[k % len(y)], "r*", ms=14,
                            label="best feasible grid point")
                    ax.legend(loc="upper right", fontsize=8)
                ax.set_xlabel(label(axes[0]))
                ax.set_ylabel(label(axes[1]))
                if log_axis(d, axes[1]):
                    ax.set_yscale("log")
            else:
                x = np.array(axes[0]["values"])
                ax.plot(x, vals, "-o", ms=3)
                for b in bounds:
                    ax.axhline(b, color="red", lw=1)
                for k in range(len(x)):
                    if bad[k]:
                        lo = x[max(k - 1, 0)] if k else x[0]
                        hi = x[min(k + 1, len(x) - 1)]
                        ax.axvspan((lo + x[k]) / 2, (hi + x[k]) / 2,
                                   color="grey", alpha=0.3, lw=0)
                ax.set_xlabel(label(axes[0]))
                ax.set_ylabel(quantity_label(q["name"]))
            if log_axis(d, axes[0]):
                ax.set_xscale("log")
            ax.set_title(wrap(f"{title}\n{q['role']}: {q['name']} "
                              "(hatched/grey: infeasible)", 70), fontsize=9)
            fig.tight_layout()
            return fig

        figures.append((name, draw))
    return figures


def tune_figures(plt, d, title):
    h = d["history"]
    f = [value(x) for x in h["objective"]]
    feas = h["feasible"]
    maximize = d["objective"]["sense"] == "maximize"

    def convergence():
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        n = range(1, len(f) + 1)
        ax.plot([k for k in n if feas[k - 1]], [f[k - 1] for k in n if feas[k - 1]],
                ".", ms=3, color="tab:blue", label="feasible evaluation")
        ax.plot([k for k in n if not feas[k - 1]],
                [f[k - 1] for k in n if not feas[k - 1]],
                ".", ms=3, color="tab:grey", label="infeasible evaluation")
        best, trace = math.nan, []
        for k in range(len(f)):
            if feas[k] and math.isfinite(f[k]):
                if math.isnan(best) or (f[k] > best if maximize else f[k] < best):
                    best = f[k]
            trace.append(best)
        ax.plot(list(n), trace, "-", color="tab:red", label="best feasible so far")
        ax.set_xlabel("evaluation")
        ax.set_ylabel("objective")
        ax.legend(fontsize=8)
        ax.set_title(wrap(f"{title}\n{d['termination']}"[:240], 80), fontsize=9)
        fig.tight_layout()
        return fig

    def variables():
        vs = d["variables"]
        fig, axs = plt.subplots(len(vs), 1, figsize=(6.4, 1.0 + 2.0 * len(vs)),
                                squeeze=False)
        for i, v in enumerate(vs):
            ax = axs[i][0]
            ax.plot([x[i] for x in h["x"]], ".", ms=2)
            ax.axhline(v["optimum"], color="tab:red", lw=1, label="optimum")
            ax.set_ylabel(f"{v['name']} [{v['unit']}]")
            if v.get("scale") == "log":
                ax.set_yscale("log")
        axs[-1][0].set_xlabel("evaluation")
        axs[0][0].legend(fontsize=8)
        fig.tight_layout()
        return fig

    return [("convergence.png", convergence), ("variables.png", variables)]



def main(argv):
    parser = argparse.ArgumentParser(prog="plot_study.py", description=__doc__.split("\n")[0])
    parser.add_argument("result", help="railid-sweep/1 or railid-tune/1 file")
    parser.add_argument("--out", required=True, help="folder for the PNGs")
    args = parser.parse_args(argv[1:])
    try:
        if os.path.exists(args.out) and not os.path.isdir(args.out):
            raise BadInput("--out: not a folder")
        data = load(args.result)
    except BadInput as e:
        sys.stderr.write(f"{PROG}: {args.result}: {e}\n")
        return 2
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        title = os.path.basename(data.get("study", "")) or "study"
        if data["format"] == SWEEP_FORMAT:
            figures = sweep_figures(plt, data, title)
        else:
            figures = tune_figures(plt, data, title)
        write_all(figures, plt, args.out, prefix=".plot_study_")
    except OSError as e:
        sys.stderr.write(f"{PROG}: {args.out}: cannot write the figures: {e.strerror or e}\n")
        return 3
    except Exception as e:  # a failure while drawing: not the user's input
        sys.stderr.write(f"{PROG}: {args.out}: cannot draw the figures: {e!r}\n")
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
