#!/usr/bin/python3
"""Writes the fuzzers' seed corpus fuzz/corpus/<target>/ from datasets/.

    fuzz/make_corpus.py

Parameter sets and studies are copied; datasets are cut to their first
RECORD_SAMPLES samples with the irregularity trimmed to the span the wheels
cover (plus a margin) and thinned, so that every input stays under
MAX_BYTES and still loads (the loader checks that the irregularity covers the
record). Irregularity, support and CSV seeds are small hand-written files in
the documented formats (docs/irregularity.md, docs/fe-engine.md,
docs/dataset-format.md). Deterministic: rerunning gives the same files.
"""
import glob
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "fuzz", "corpus")
MAX_BYTES = 64 * 1024
RECORD_SAMPLES = 48
# Metres of irregularity kept on either side of the record's x0 .. x0 + v T;
# more than the largest wheel offset |L_i| of the bundled vehicles (~14 m).
MARGIN_M = 25.0
MAX_PROFILE_VALUES = 500


def write(target, name, text):
    folder = os.path.join(CORPUS, target)
    os.makedirs(folder, exist_ok=True)
    data = text.encode("utf-8")
    if len(data) > MAX_BYTES:
        sys.exit(f"make_corpus: {target}/{name}: {len(data)} bytes > {MAX_BYTES}")
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def copy_folder(target, pattern):
    for path in sorted(glob.glob(os.path.join(ROOT, pattern))):
        with open(path, encoding="utf-8") as f:
            write(target, os.path.basename(path), f.read())


def cut_dataset(d):
    rec = d["record"]
    rec["contact_force"] = [c[:RECORD_SAMPLES] for c in rec["contact_force"]]
    if "irregularity" in d:
        irr = d["irregularity"]
        duration = (RECORD_SAMPLES - 1) / rec["sample_rate"]
        lo = rec["x0"] - MARGIN_M
        hi = rec["x0"] + d["params"]["v"] * duration + MARGIN_M
        first = max(0, int((lo - irr["x_start"]) / irr["dx"]))
        last = min(len(irr["values"]), int((hi - irr["x_start"]) / irr["dx"]) + 2)
        step = max(1, -(-(last - first) // MAX_PROFILE_VALUES))
        irr["values"] = irr["values"][first:last:step]
        irr["x_start"] = irr["x_start"] + first * irr["dx"]
        irr["dx"] = irr["dx"] * step
    return d


def datasets():
    for path in sorted(glob.glob(os.path.join(ROOT, "datasets", "synthetic", "*.json"))):
        with open(path, encoding="utf-8") as f:
            d = json.load(f)
        name = os.path.basename(path)
        write("dataset", name, json.dumps(cut_dataset(d)))
    # The minimal form: no irregularity, truth, fit or description.
    with open(os.path.join(ROOT, "datasets", "params", "manchester_ballasted.json")) as f:
        params = json.load(f)
    minimal = {"format": "railid-dataset/1", "params": params,
               "record": {"sample_rate": 1000.0, "x0": 0.0,
                          "contact_force": [[1e5, 1.01e5, 0.99e5]] * 4}}
    write("dataset", "minimal.json", json.dumps(minimal))


def irregularities():
    copy_folder("irregularity", "datasets/irregularity/*.json")
    write("irregularity", "full_spec.json", json.dumps({
        "seed": 12345,
        "components": [
            {"spectrum": "german_low", "wavelength_m": [1, 50], "scale": 2.5,
             "harmonics": 300},
            {"spectrum": "fra_6"},
            {"spectrum": "rail_roughness"},
            {"harmonic": {"amplitude_m": 1e-3, "wavelength_m": 2, "phase_rad": 0.25}},
            {"dip": {"x_m": 40, "depth_m": 2e-3, "length_m": 1}},
            {"joints": {"x_first_m": -3, "spacing_m": 25, "depth_m": 1e-3,
                        "length_m": 0.5}},
            # Relative to datasets/irregularity/, where the fuzzer anchors it.
            {"profile_file": "../../fuzz/corpus/csv/profile_measured.csv"}]}, indent=1))
    write("irregularity", "sampled.json", json.dumps(
        {"x_start": -2.0, "dx": 0.25, "values": [0.0, 1e-4, -2e-4, 5e-5, 0.0, 3e-4]}))


def supports():
    head = {"format": "railid-fe-support/1"}
    write("fe_support", "continuous.json", json.dumps(dict(head, type="continuous", default={"s": 9.4e7, "k": 5.3e4}, segments=[{"x_start": 100, "x_end": 160, "s": 4e7}])))
    write("fe_support", "discrete.json", json.dumps(dict(
        head, type="discrete", spacing=0.65, offset=0.1,
        default={"pad_stiffness": 1e8, "pad_damping": 1.5e5, "sleeper_mass": 251.0,
                 "ballast_mass": 1062.8, "ballast_stiffness": 2.755e8,
                 "ballast_damping": 1.176e5, "subgrade_stiffness": 1.55e8,
                 "subgrade_damping": 6.23e4},
        segments=[{"x_start": 10, "x_end": 20, "ballast_stiffness": 5e7},
                  {"x_start": 30, "x_end": 31.5, "pad_stiffness": 2e8}])))


def layered_params():
    """The Manchester set on the published layered track (issue 17)."""
    with open(os.path.join(ROOT, "datasets", "params", "manchester_ballasted.json")) as f:
        base = json.load(f)
    for model in ("two_layer", "three_layer"):
        p = json.loads(json.dumps(base))
        del p["track"]["s"], p["track"]["k"]
        layers = {"model": model, "s_pad": 2.1667e8, "k_pad": 2.5e5, "m_sleeper": 418.3,
                  "s_ballast": 1.653e8, "k_ballast": 6.79e4}
        if model == "three_layer":
            layers.update({"s_ballast": 4.592e8, "k_ballast": 1.96e5, "m_ballast": 1771.0,
                           "s_subgrade": 2.583e8, "k_subgrade": 1.038e5})
        p["track"]["foundation"] = layers
        write("params", f"layered_{model}.json", json.dumps(p) + "\n")


def csvs():
    rows = [(n / 2048, 1.1e5 + 10 * n, 1.09e5 - 7 * n, 1.12e5 + n, 1.1e5) for n in range(12)]
    write("csv", "forces_time.csv", "t [s],F1 [N],F2 [N],F3 [N],F4 [N]\n" +
          "".join(f"{t:.7f},{a},{b},{c},{d}\n" for t, a, b, c, d in rows))
    write("csv", "forces_plain.csv", "\ufeff# measured forces, N\r\n" +
          "".join(f"{a}, {b}, {c}, {d} # row\r\n" for _, a, b, c, d in rows))
    write("csv", "profile_grid.csv", "x,r\n" +
          "".join(f"{-1 + 0.005 * j:.3f},{1e-4 * ((j * 7) % 5 - 2):.1e}\n" for j in range(16)))
    write("csv", "profile_measured.csv", "# x [m], r [m]\nx,r\n" +
          "".join(f"{0.3 * j + 0.01 * (j % 3):.2f},{2e-4 * ((j * 3) % 7 - 3):.1e}\n"
                  for j in range(16)))


def main():
    copy_folder("params", "datasets/params/*.json")
    layered_params()
    copy_folder("study", "datasets/studies/*.json")
    datasets()
    irregularities()
    supports()
    csvs()


if __name__ == "__main__":
    main()
