#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Writes the start of a bundled dataset the way three measurement systems
export it (the files of import_export_styles_test.cc, docs/import.md):

  A  a DAQ with German locale: ';' separator, decimal comma, a header with
     units, time in ms to 0.1 ms, forces in kN to 0.1 N, an extra speed
     column, two missing samples (an empty cell and "NaN"); the profile as
     "Weg [m];Hoehe [mm]" with positions to 7 decimals.
  B  a logger: '#' metadata lines, tab separator, columns in another order
     with a temperature column, time in s to 1 us, forces in N to 0.01 N;
     the profile as x in mm to 1e-4 mm, r in um to 1e-3 um, a flag column.
  C  a script: blank-separated, no header, no time column, 10 significant
     digits in exponent form, both files.

plus two unit mistakes (forces in kN, a profile in mm, neither said in the
header). Only the standard library: the numbers are formatted here, from the
dataset's own values, not by railid.

usage: export_styles.py DATASET OUT_DIR SAMPLES FIRST_POINT POINTS
"""
import json
import math
import os
import sys


def comma(text):
    return text.replace(".", ",")


def main():
    dataset, out, samples, first, points = sys.argv[1:6]
    samples, first, points = int(samples), int(first), int(points)
    with open(dataset) as f:
        d = json.load(f)
    rate = d["record"]["sample_rate"]
    forces = [channel[:samples] for channel in d["record"]["contact_force"]]
    grid = d["irregularity"]
    x = [grid["x_start"] + (first + j) * grid["dx"] for j in range(points)]
    r = grid["values"][first:first + points]
    v_kmh = d["params"]["v"] * 3.6
    os.makedirs(out, exist_ok=True)

    def write(name, lines):
        with open(os.path.join(out, name), "w", newline="") as f:
            f.write("".join(lines))

    # Style A.
    lines = ["Zeit [ms];v [km/h];Radsatz1 [kN];Radsatz2 [kN];Radsatz3 [kN];"
             "Radsatz4 [kN]\r\n"]
    for n in range(samples):
        cells = ["%.1f" % (1e3 * n / rate), "%.1f" % v_kmh]
        cells += ["%.4f" % (forces[i][n] / 1e3) for i in range(4)]
        if n == 100:
            cells[3] = ""  # wheel 2
        if n == 200:
            cells[4] = "NaN"  # wheel 3
        lines.append(";".join(comma(c) for c in cells) + "\r\n")
    write("A_forces.csv", lines)
    lines = ["Weg [m];Hoehe [mm]\r\n"]
    lines += [comma("%.7f;%.6f\r\n" % (x[j], 1e3 * r[j])) for j in range(points)]
    write("A_profile.csv", lines)

    # Style B.
    lines = ["# Logger export\n", "# sample rate: %g Hz\n" % rate,
             "Time(s)\tF4\tF3\tF2\tF1\tTemp\n"]
    for n in range(samples):
        lines.append("%.6f\t%.2f\t%.2f\t%.2f\t%.2f\t21.5\n" %
                     (n / rate, forces[3][n], forces[2][n], forces[1][n],
                      forces[0][n]))
    write("B_forces.txt", lines)
    lines = ["# profile, positions in mm, level in um\n", "x_mm\tr_um\tflag\n"]
    lines += ["%.4f\t%.3f\t0\n" % (1e3 * x[j], 1e6 * r[j]) for j in range(points)]
    write("B_profile.txt", lines)

    # Style C.
    write("C_forces.dat", ["  ".join("%.9e" % forces[i][n] for i in range(4)) +
                           "\n" for n in range(samples)])
    write("C_profile.dat",
          ["%.9e %.9e\n" % (x[j], r[j]) for j in range(points)])

    # Unit mistakes: the header says nothing of the units.
    lines = ["time,F1,F2,F3,F4\n"]
    for n in range(samples):
        lines.append("%.7f," % (n / rate) +
                     ",".join("%.4f" % (forces[i][n] / 1e3) for i in range(4)) +
                     "\n")
    write("mistake_kN.csv", lines)
    write("mistake_mm.csv", ["x,r\n"] + ["%.17g,%.9g\n" % (x[j], 1e3 * r[j])
                                          for j in range(points)])
    assert all(math.isfinite(v) for v in r)


if __name__ == "__main__":
    main()
