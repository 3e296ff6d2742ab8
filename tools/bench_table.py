#!/usr/bin/env python3
"""Prints railid's benchmark goals (bench/goals.json) beside the figures that
Google Benchmark measured (its --benchmark_out JSON files), as one Markdown
table on stdout.

  tools/bench_table.py GOALS.json RESULT.json [RESULT.json ...]
"""
import json
import sys

# Google Benchmark's time units, in seconds.
UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def fail(message):
    print("bench_table: " + message, file=sys.stderr)
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")


def seconds(entry, metric):
    """The metric of one benchmark entry, in seconds."""
    if metric in ("cpu_time", "real_time"):
        return entry[metric] * UNIT_SECONDS[entry["time_unit"]]
    # Counters with kIsRate | kInvert are seconds per item.
    return entry[metric]


def main(argv):
    if len(argv) < 3:
        fail("usage: bench_table.py GOALS.json RESULT.json [RESULT.json ...]")
    goals = load(argv[1])
    measured = {}
    context = None
    for path in argv[2:]:
        result = load(path)
        context = context or result.get("context")
        for entry in result.get("benchmarks", []):
            if entry.get("run_type", "iteration") == "iteration":
                measured.setdefault(entry["name"].split("/")[0], entry)
    rows = []
    met = missing = 0
    for row in goals["rows"]:
        unit = row["unit"]
        value = None
        if "ratio" in row:
            top, bottom = (measured.get(n) for n in row["ratio"])
            if top and bottom:
                value = seconds(top, "cpu_time") / seconds(bottom, "cpu_time")
        else:
            entry = measured.get(row["benchmark"])
            if entry:
                value = seconds(entry, row["metric"]) / UNIT_SECONDS[unit]
        if "goal" in row:
            goal_text = f"<= {row['goal']:g} {unit}"
            ok = value is not None and value <= row["goal"]
        elif "goal_min" in row:
            goal_text = f">= {row['goal_min']:g} {unit}"
            ok = value is not None and value >= row["goal_min"]
        else:
            goal_text, ok = "-", None
        if value is None:
            missing += 1
            shown, verdict = "not measured", "-"
        else:
            shown = f"{value:.3g} {unit}"
            verdict = "-" if ok is None else ("met" if ok else "NOT met")
            met += ok is True
        rows.append((row["what"], shown, goal_text, verdict, f"#{row['issue']}"))
    print("| what | measured (CPU) | goal | | issue |")
    print("|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    goals_total = sum(1 for r in goals["rows"] if "goal" in r or "goal_min" in r)
    if context:
        cpus = context.get("num_cpus", "?")
        mhz = context.get("mhz_per_cpu", "?")
        print(f"\n{met} of {goals_total} goals met; {missing} rows not measured. "
              f"Machine: {cpus} CPUs at {mhz} MHz, {context.get('host_name', '?')}, "
              f"{context.get('date', '?')}.")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
