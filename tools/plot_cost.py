# SPDX-License-Identifier: MIT
"""The cost-history figure of tools/plot_fit.py: one panel per Ceres stage
(model.json's cost_stages), because the band-power stage's cost is
dimensionless and the record stage's is in N^2; an older model.json without
stages gives one panel that says it mixes them."""

import json
import math

import numpy as np

from plot_output import no_data, wrap


STAGE_UNITS = {"band-power": "cost 0.5 $\\sum e^2$ [-] (dimensionless)",
               "record": "cost 0.5 $\\sum e^2$ [N$^2$]",
               "robust record": "robust cost [N$^2$]"}


def load_stages(path, n):
    """[(name, first, last)] of model.json's cost_stages, or [] when it has
    none (an older model.json) or cannot be read (plot_fit.py reports that
    itself): the history is then drawn on one axis."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError):
        return []
    if not isinstance(data, dict):
        return []
    stages = data.get("cost_stages") or []
    out = []
    for k, st in enumerate(stages):
        first = int(st.get("first", 0))
        last = int(stages[k + 1]["first"]) if k + 1 < len(stages) else n
        if 0 <= first < last <= n:
            out.append((str(st.get("name", "stage")), first, last))
    return out


def draw_cost(plt, fit, title):
    history = np.asarray(fit["cost_history"], dtype=float)
    stages = fit.get("stages") or []
    if not stages:
        stages = [("", 0, len(history))]
    fig, axes = plt.subplots(1, len(stages), figsize=(4.5 * len(stages) + 1, 5),
                             squeeze=False)
    for ax, (name, first, last) in zip(axes[0], stages):
        part = history[first:last]
        k = np.arange(len(part))
        keep = np.isfinite(part) & (part > 0)
        if np.any(keep):
            ax.semilogy(k[keep], part[keep], marker="o", ms=3, lw=1.0, color="tab:blue")
            ax.set_xlabel(f"iteration of the {name} stage" if name else "iteration")
            ax.set_ylabel(STAGE_UNITS.get(name, "cost 0.5 $\\sum e^2$ (stages unknown: "
                                                "band-power [-] then record [N$^2$])"))
            ax.grid(True, which="both", lw=0.3)
            if len(part) < 12:
                ax.set_xticks(k)
            if name:
                ax.set_title(f"{name} stage", fontsize=9)
        else:
            no_data(ax, "no iterations recorded" if len(part) == 0 else
                    "the cost is zero at every iteration")
    facts = [fit["method"] and f"{fit['method']} search"]
    if fit["iterations"] is not None:
        facts.append(f"{fit['iterations']} iterations")
    if fit["evaluations"] is not None:
        facts.append(f"{fit['evaluations']} evaluations")
    if math.isfinite(fit["cost"]):
        facts.append(f"final cost {fit['cost']:.4g} N$^2$")
    if math.isfinite(fit["sigma"]):
        facts.append(f"noise $\\sigma$ {fit['sigma']:.3g} N")
    termination = fit["termination"][:100]
    fig.suptitle(f"{wrap(title)}\n{', '.join(s for s in facts if s)}"
                 + (f"\n{termination}" if termination else ""), fontsize=9)
    fig.tight_layout()
    return fig
