#!/usr/bin/python3
"""Plot the result of `identify fit` (docs/identification.md).

    tools/plot_fit.py DATASET.json FIT.json --out DIR

Reads the railid-dataset/1 file, the railid-fit/1 result FIT.json and the
railid-fit-model/1 file model.json next to it (the modelled total contact
forces at the estimate, written by `identify fit --plot DIR`), and writes five
PNGs into DIR:

  forces_time.png      measured and fitted force of each wheel [kN] versus
                       time over a zoom of about 1 s in the middle of the
                       record (the whole record when it is shorter);
  forces_spectrum.png  Welch PSDs [N^2/Hz] of the measured and fitted forces
                       and of their difference, per wheel, log-log, the fit
                       band shaded (Hann window, 50 % overlap, segment means
                       removed, segment length the largest power of two not
                       above n/8, at least 8 and at most 8192 samples);
  transfer.png         the non-parametric estimate
                           H_i(f) = S_{r_c F_i}(f) / S_{r_c r_c}(f)
                       with r_c(t) = r(x0 + v t), the dataset's irregularity
                       at the carbody centre (linear interpolation), from the
                       measured record and, by the same estimator, from the
                       model record: magnitude [N/m], phase [deg] (shown
                       as the phase of H_i exp(-2 pi i f L_i / v), the
                       wheel's own delay removed) and the coherence gamma^2;
                       the measured estimate has the 95 % band |H| (1 +-
                       1.96 sqrt((1 - gamma^2) / (2 n_d gamma^2))) (phase +-
                       the same in rad), n_d the number of segments. Welch
                       as above, but the segment is lengthened (up to n/2)
                       towards 4 max|L_i| / v. The estimator is biased (the
                       wheels see r at x_c + L_i, and segments leak), but it
                       is applied to both records, so the bias cancels in
                       the comparison. Bins where S_{r_c r_c} is below 1e-10
                       of its maximum carry no excitation and are left out;
  cost_history.png     the cost 0.5 sum e^2 per iteration, log y, one panel
                       per Ceres stage (model.json's cost_stages): the
                       band-power stage's cost is dimensionless, the record
                       stage's in N^2, so they never share an axis;
  correlation.png      the correlation matrix of the estimates, with numbers.

Nothing is written unless every input is valid; then the figures are drawn
into temporary files in DIR and renamed into place (DIR is created when
missing). Exit codes: 0 success, 2 bad input (unreadable or malformed file,
bad option), 3 failure while drawing or writing.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_cost import draw_cost, load_stages  # noqa: E402
from plot_output import no_data, wrap, write_all  # noqa: E402

import numpy as np

DATASET_FORMAT = "railid-dataset/1"
FIT_FORMAT = "railid-fit/1"
MODEL_FORMAT = "railid-fit-model/1"
PROG = "plot_fit"
FIGURES = ["forces_time.png", "forces_spectrum.png", "transfer.png",
           "cost_history.png", "correlation.png"]
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
ZOOM_S = 1.0


class BadInput(Exception):
    """A problem with an input file or the options (exit code 2)."""

    def __init__(self, path, message):
        super().__init__(message)
        self.path = path


def number(value, where, positive=False, allow_null=False):
    if value is None and allow_null:
        return math.nan
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{where}: {json.dumps(value)[:40]} is not a number")
    x = float(value)
    if not math.isfinite(x) or (positive and x <= 0.0):
        raise ValueError(f"{where}: {value} is not a {'positive' if positive else 'finite'} number")
    return x


def member(obj, key, where):
    if not isinstance(obj, dict):
        raise ValueError(f"{where or '/'}: expected a JSON object")
    if key not in obj:
        raise ValueError(f"{where}/{key}: missing key \"{key}\"")
    return obj[key]


def read_json(path, fmt):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as e:
        raise BadInput(path, f"cannot read the file: {e.strerror}")
    except ValueError as e:
        raise BadInput(path, f"not a JSON document: {e}")
    try:
        found = member(data, "format", "")
    except ValueError as e:
        raise BadInput(path, str(e))
    if found != fmt:
        raise BadInput(path, f"/format: the format is {json.dumps(found)[:40]}: expected \"{fmt}\"")
    return data


def force_channels(forces, where, unit="N"):
    if not isinstance(forces, list) or len(forces) != 4:
        raise ValueError(f"{where}: expected an array of 4 arrays (wheels 1..4) in {unit}")
    channels = []
    for i, channel in enumerate(forces):
        at = f"{where}/{i}"
        if not isinstance(channel, list) or len(channel) < 2:
            raise ValueError(f"{at}: expected an array of at least 2 forces in {unit}")
        if len(channel) != len(forces[0]):
            raise ValueError(f"{at}: wheel {i + 1} has {len(channel)} samples but wheel 1 has "
                             f"{len(forces[0])}: expected equal lengths")
        for n, x in enumerate(channel):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise ValueError(f"{at}/{n}: {json.dumps(x)[:40]} is not a finite force in {unit}")
        channels.append(np.asarray(channel, dtype=float))
    return channels


def load_dataset(path):
    data = read_json(path, DATASET_FORMAT)
    try:
        record = member(data, "record", "")
        rate = number(member(record, "sample_rate", "/record"), "/record/sample_rate",
                      positive=True)
        x0 = number(member(record, "x0", "/record"), "/record/x0")
        channels = force_channels(member(record, "contact_force", "/record"),
                                  "/record/contact_force")
        params = member(data, "params", "")
        vehicle = member(params, "vehicle", "/params")
        l = [number(member(vehicle, f"l{k}", "/params/vehicle"), f"/params/vehicle/l{k}")
             for k in range(1, 7)]
        v = number(member(params, "v", "/params"), "/params/v")
        offsets = [l[4] + (l[0] + l[1]) / 2, l[4] - (l[0] + l[1]) / 2,
                   -l[5] + (l[2] + l[3]) / 2, -l[5] - (l[2] + l[3]) / 2]
        profile = None
        if "irregularity" in data:
            irr = data["irregularity"]
            x_start = number(member(irr, "x_start", "/irregularity"), "/irregularity/x_start")
            dx = number(member(irr, "dx", "/irregularity"), "/irregularity/dx", positive=True)
            values = member(irr, "values", "/irregularity")
            if not isinstance(values, list) or len(values) < 2:
                raise ValueError("/irregularity/values: expected an array of at least 2 values "
                                 "in m")
            values = np.asarray([number(r, f"/irregularity/values/{j}")
                                 for j, r in enumerate(values)])
            profile = (x_start, dx, values)
            n = len(channels[0])
            lo, hi = x0, x0 + v * (n - 1) / rate
            end = x_start + dx * (len(values) - 1)
            slack = 1e-9 * dx
            if lo < x_start - slack or hi > end + slack:
                raise ValueError(f"/irregularity: covers x = [{x_start:.6g}, {end:.6g}] m, but the "
                                 f"carbody centre moves over [{lo:.6g}, {hi:.6g}] m: expected a "
                                 f"profile covering the record")
    except ValueError as e:
        raise BadInput(path, str(e))
    description = data.get("description", "")
    return {"rate": rate, "x0": x0, "channels": channels, "v": v, "offsets": offsets,
            "profile": profile, "description": description if isinstance(description, str) else ""}


def load_fit(path):
    data = read_json(path, FIT_FORMAT)
    try:
        names = member(data, "parameters", "")
        if not isinstance(names, list) or not all(isinstance(s, str) for s in names):
            raise ValueError("/parameters: expected an array of parameter names")
        n = len(names)
        estimates = member(data, "estimates", "")
        std_error = member(data, "std_error", "")
        units = data.get("units", {})
        truth = data.get("truth", {})
        est, err, unit, true = [], [], [], []
        for name in names:
            est.append(number(member(estimates, name, "/estimates"), f"/estimates/{name}",
                              allow_null=True))
            err.append(number(member(std_error, name, "/std_error"), f"/std_error/{name}",
                              allow_null=True))
            unit.append(units.get(name, "") if isinstance(units, dict) else "")
            t = truth.get(name) if isinstance(truth, dict) else None
            true.append(number(t, f"/truth/{name}") if t is not None else None)
        correlation = member(data, "correlation", "")
        if not isinstance(correlation, list) or (correlation and len(correlation) != n):
            raise ValueError(f"/correlation: expected an array of {n} rows of {n} numbers")
        matrix = []
        for r, row in enumerate(correlation):
            if not isinstance(row, list) or len(row) != n:
                raise ValueError(f"/correlation/{r}: expected an array of {n} numbers")
            matrix.append([number(x, f"/correlation/{r}/{c}", allow_null=True)
                           for c, x in enumerate(row)])
        history = member(data, "cost_history", "")
        if not isinstance(history, list):
            raise ValueError("/cost_history: expected an array of costs in N^2")
        history = [number(c, f"/cost_history/{k}", allow_null=True)
                   for k, c in enumerate(history)]
        quality = member(data, "fit_quality", "")
        band = member(quality, "band_hz", "/fit_quality")
        if not isinstance(band, list) or len(band) != 2:
            raise ValueError("/fit_quality/band_hz: expected [f_lo, f_hi] in Hz")
        band = [number(f, f"/fit_quality/band_hz/{k}") for k, f in enumerate(band)]
        nrmse = quality.get("nrmse_time")
        if not (isinstance(nrmse, list) and len(nrmse) == 4):
            nrmse = [None] * 4
        nrmse = [number(x, "/fit_quality/nrmse_time", allow_null=True) if x is not None
                 else math.nan for x in nrmse]
        extras = {}
        for key in ("cost", "sigma"):
            extras[key] = number(data[key], f"/{key}", allow_null=True) if key in data else math.nan
        for key in ("method", "termination"):
            extras[key] = str(data.get(key, ""))
        for key in ("iterations", "evaluations"):
            value = data.get(key)
            extras[key] = value if isinstance(value, int) and not isinstance(value, bool) else None
    except ValueError as e:
        raise BadInput(path, str(e))
    return {"names": names, "estimates": est, "std_error": err, "units": unit,
            "truth": true, "correlation": matrix, "cost_history": history,
            "band": band, "nrmse": nrmse, **extras}


def load_model(path, dataset):
    data = read_json(path, MODEL_FORMAT)
    try:
        rate = number(member(data, "sample_rate", ""), "/sample_rate", positive=True)
        channels = force_channels(member(data, "contact_force", ""), "/contact_force")
        if abs(rate - dataset["rate"]) > 1e-12 * dataset["rate"]:
            raise ValueError(f"/sample_rate: {rate:g} Hz differs from the dataset's "
                             f"{dataset['rate']:g} Hz: expected the model of this dataset")
        n = len(dataset["channels"][0])
        # A fit whose profile starts late leaves out the first samples
        # (the start-up transient's track part): no model there.
        first = int(data.get("first_sample", 0))
        if first > 0:
            channels = [np.concatenate([np.full(first, np.nan), c]) for c in channels]
        if len(channels[0]) != n:
            raise ValueError(f"/contact_force: {len(channels[0])} samples per wheel but the "
                             f"dataset has {n}: expected the model of this dataset")
    except ValueError as e:
        raise BadInput(path, str(e))
    return channels


# --------------------------------------------------------------------------
# Spectral estimates.

def segment_length(n):
    """Welch segment length: the largest power of two <= n/8, in [8, 8192], <= n."""
    target = max(n // 8, 8)
    length = 1 << (target.bit_length() - 1)
    return min(length, 8192, n)


def segment_spectra(x, length):
    """rfft of each Hann-windowed, mean-removed segment (50 % overlap)."""
    step = max(length // 2, 1)
    window = np.hanning(length) if length > 2 else np.ones(length)
    out = []
    for start in range(0, len(x) - length + 1, step):
        segment = x[start:start + length]
        out.append(np.fft.rfft((segment - segment.mean()) * window))
    return np.array(out), window


def welch_psd(x, rate, length):
    """One-sided PSD [unit^2/Hz] and the frequencies."""
    spectra, window = segment_spectra(x, length)
    psd = np.mean(np.abs(spectra) ** 2, axis=0) / (rate * np.sum(window ** 2))
    if length % 2 == 0:
        psd[1:-1] *= 2.0
    else:
        psd[1:] *= 2.0
    return np.fft.rfftfreq(length, 1.0 / rate), psd


def transfer_estimate(r, forces, length):
    """H = S_rF / S_rr and gamma^2 per channel; scale factors cancel."""
    rs, _ = segment_spectra(r, length)
    s_rr = np.mean(np.abs(rs) ** 2, axis=0)
    out = []
    for f in forces:
        fs, _ = segment_spectra(f, length)
        s_rf = np.mean(np.conj(rs) * fs, axis=0)
        s_ff = np.mean(np.abs(fs) ** 2, axis=0)
        with np.errstate(divide="ignore", invalid="ignore"):
            h = s_rf / s_rr
            coherence = np.abs(s_rf) ** 2 / (s_rr * s_ff)
        out.append((h, np.clip(np.nan_to_num(coherence), 0.0, 1.0)))
    return s_rr, out, rs.shape[0]


def transfer_segment_length(n, rate, delay):
    """Welch's length, raised towards 4 delays (at most n/2) to limit the bias."""
    length = segment_length(n)
    half = 1 << (max(n // 2, 8).bit_length() - 1)
    need = 4.0 * delay * rate
    while length < need and length * 2 <= min(half, n):
        length *= 2
    return length


# --------------------------------------------------------------------------
# Figures.

def band_span(ax, band, fmin):
    lo, hi = band
    if hi > fmin:
        ax.axvspan(max(lo, fmin), hi, color="0.92", zorder=0, label=f"fit band {lo:g}-{hi:g} Hz")


def draw_time(plt, d, model, fit, title):
    rate, channels = d["rate"], d["channels"]
    n = len(channels[0])
    t = np.arange(n) / rate
    duration = (n - 1) / rate
    if duration <= 1.2 * ZOOM_S:
        lo, hi = 0, n
    else:
        half = int(round(ZOOM_S * rate / 2))
        lo = max(n // 2 - half, 0)
        hi = min(lo + 2 * half + 1, n)
    fig, axes = plt.subplots(4, 1, figsize=(10, 10), sharex=True)
    for i, ax in enumerate(axes):
        ax.plot(t[lo:hi], channels[i][lo:hi] / 1e3, lw=0.8, color=COLOURS[i], label="measured")
        ax.plot(t[lo:hi], model[i][lo:hi] / 1e3, lw=0.9, ls="--", color="k", label="fitted model")
        nrmse = fit["nrmse"][i]
        note = f", nrmse {nrmse:.3g} (whole record)" if math.isfinite(nrmse) else ""
        ax.set_title(f"wheel {i + 1}{note}", fontsize=9)
        ax.set_ylabel("force [kN]")
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=8, loc="upper right", ncol=2)
    axes[-1].set_xlabel("time t [s]")
    v, x0 = d["v"], d["x0"]
    if v > 0:
        top = axes[0].secondary_xaxis("top", functions=(lambda s: x0 + v * s,
                                                        lambda x: (x - x0) / v))
        top.set_xlabel("carbody centre x0 + v t [m]", fontsize=8)
    span = (f"t in [{t[lo]:.3g}, {t[hi - 1]:.3g}] s of [0, {duration:.3g}] s"
            if (lo, hi) != (0, n) else f"the whole record, {duration:.3g} s")
    fig.suptitle(f"{wrap(title)}\nmeasured and fitted contact forces (compression +), {span}",
                 fontsize=10)
    fig.tight_layout()
    return fig


def draw_spectrum(plt, d, model, fit, title):
    rate, channels = d["rate"], d["channels"]
    n = len(channels[0])
    length = segment_length(n)
    fmin = rate / length
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), sharex=True)
    for i, ax in enumerate(axes.flat):
        for series, style, label in ((channels[i], dict(color=COLOURS[i], lw=0.9), "measured"),
                                     (model[i], dict(color="k", lw=0.8, ls="--"), "fitted model"),
                                     (channels[i] - model[i], dict(color="0.55", lw=0.6),
                                      "measured - fitted")):
            freq, psd = welch_psd(series, rate, length)
            keep = (freq > 0) & (psd > 0)
            if np.any(keep):
                ax.loglog(freq[keep], psd[keep], label=label, **style)
        band_span(ax, fit["band"], fmin)
        ax.set_title(f"wheel {i + 1}", fontsize=9)
        ax.set_ylabel("PSD [N$^2$/Hz]")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("frequency f [Hz]")
    fig.suptitle(f"{wrap(title, 90)}\nWelch: Hann, 50 % overlap, {length} samples per segment "
                 f"({fmin:.3g} Hz resolution)", fontsize=10)
    fig.tight_layout()
    return fig


def draw_transfer(plt, d, model, fit, title):
    rate, channels = d["rate"], d["channels"]
    n = len(channels[0])
    v, x0 = d["v"], d["x0"]
    if d["profile"] is None or v <= 0:
        fig, ax = plt.subplots(figsize=(10, 4))
        no_data(ax, "no irregularity in the dataset: H_i = S_rF / S_rr cannot be estimated"
                if d["profile"] is None else "v = 0: the irregularity does not excite the record")
        fig.suptitle(wrap(title), fontsize=10)
        return fig
    x_start, dx, values = d["profile"]
    grid = x_start + dx * np.arange(len(values))
    r = np.interp(x0 + v * np.arange(n) / rate, grid, values)
    delay = max(abs(L) for L in d["offsets"]) / v
    length = transfer_segment_length(n, rate, delay)
    freq = np.fft.rfftfreq(length, 1.0 / rate)
    s_rr, measured, n_d = transfer_estimate(r, channels, length)
    _, fitted, _ = transfer_estimate(r, model, length)
    # Bins without excitation give no estimate.
    excited = (freq > 0) & (s_rr > 1e-10 * np.max(s_rr)) if np.max(s_rr) > 0 else freq < 0
    fig, axes = plt.subplots(3, 4, figsize=(15, 9.5), sharex=True)
    if not np.any(excited):
        for ax in axes.flat:
            no_data(ax, "the irregularity at the carbody centre is constant")
    for i in range(4):
        ax_m, ax_p, ax_c = axes[0, i], axes[1, i], axes[2, i]
        if not np.any(excited):
            break
        f = freq[excited]
        h, g2 = measured[i][0][excited], measured[i][1][excited]
        hm, g2m = fitted[i][0][excited], fitted[i][1][excited]
        with np.errstate(divide="ignore", invalid="ignore"):
            e = 1.96 * np.sqrt((1.0 - g2) / (2.0 * n_d * g2))
        e = np.where(np.isfinite(e), e, np.inf)
        mag = np.abs(h)
        lower = np.maximum(mag * (1.0 - e), mag * 1e-3)
        upper = mag * (1.0 + np.minimum(e, 1e3))
        ax_m.fill_between(f, lower, upper, color=COLOURS[i], alpha=0.2, lw=0,
                          label="measured, 95 % band")
        ax_m.loglog(f, mag, color=COLOURS[i], lw=0.9, marker=".", ms=2, label="measured")
        ax_m.loglog(f, np.abs(hm), color="k", lw=0.8, ls="--", marker=".", ms=2,
                    label="fitted model")
        # Wheel i sees r_c(t + L_i / v): its own delay is removed from the
        # phase (the same rotation for both estimates).
        turn = np.exp(-2j * math.pi * f * d["offsets"][i] / v)
        phase = np.degrees(np.angle(h * turn))
        spread = np.degrees(np.minimum(e, math.pi))
        ax_p.fill_between(f, phase - spread, phase + spread, color=COLOURS[i], alpha=0.2, lw=0)
        ax_p.semilogx(f, phase, color=COLOURS[i], lw=0, marker=".", ms=2.5)
        ax_p.semilogx(f, np.degrees(np.angle(hm * turn)), color="k", lw=0, marker="x", ms=2.5)
        ax_p.set_ylim(-200, 200)
        ax_p.set_yticks([-180, -90, 0, 90, 180])
        ax_c.semilogx(f, g2, color=COLOURS[i], lw=0.9, marker=".", ms=2, label="measured")
        ax_c.semilogx(f, g2m, color="k", lw=0.8, ls="--", label="fitted model")
        ax_c.set_ylim(-0.02, 1.05)
        for ax in (ax_m, ax_p, ax_c):
            band_span(ax, fit["band"], rate / length)
            ax.grid(True, which="major", lw=0.3)
            ax.grid(True, which="minor", axis="x", lw=0.15)
        ax_m.set_title(f"wheel {i + 1} (L = {d['offsets'][i]:.4g} m, delay "
                       f"{d['offsets'][i] / v:.3g} s)", fontsize=9)
        ax_c.set_xlabel("frequency f [Hz]")
        if i == 0:
            ax_m.set_ylabel("|H| [N/m]")
            ax_p.set_ylabel("phase of $\\hat H_i\\,e^{-2\\pi i f L_i/v}$ [deg]")
            ax_c.set_ylabel("coherence $\\gamma^2$")
            ax_m.legend(fontsize=7)
            ax_c.legend(fontsize=7)
    fig.suptitle(f"{wrap(title, 110)}\n$\\hat H_i(f) = S_{{r_c F_i}} / S_{{r_c r_c}}$, "
                 f"$r_c(t) = r(x_0 + v t)$ "
                 f"at the carbody centre;\nWelch, Hann, 50 % overlap, {length} samples per "
                 f"segment ({rate / length:.3g} Hz), $n_d$ = {n_d} segments", fontsize=10)
    fig.text(0.5, 0.005,
             "The same estimator is applied to the measured and to the model record, so its "
             "bias (the wheel delays L_i / v, leakage) cancels in the comparison.\n95 % band: "
             "|H| (1 $\\pm$ 1.96 $\\sqrt{(1-\\gamma^2)/(2 n_d \\gamma^2)}$), phase $\\pm$ the "
             "same in rad; the phase is shown with the wheel's own delay L_i / v removed.",
             ha="center", va="bottom", fontsize=8, color="0.25")
    fig.tight_layout(rect=(0, 0.045, 1, 1))
    return fig


def draw_correlation(plt, fit, title):
    names = fit["names"]
    n = len(names)
    size = max(4.5, 1.1 * n + 3)
    fig, ax = plt.subplots(figsize=(size + 1, size))
    matrix = np.asarray(fit["correlation"], dtype=float) if fit["correlation"] else None
    if matrix is None or n == 0:
        no_data(ax, "no correlation matrix (the covariance is not available)")
    else:
        cmap = plt.get_cmap("RdBu_r").copy()
        cmap.set_bad("0.82")  # undefined correlations, grey rather than white (0)
        image = ax.imshow(np.ma.masked_invalid(matrix), cmap=cmap, vmin=-1.0, vmax=1.0)
        for r in range(n):
            for c in range(n):
                x = matrix[r, c]
                text = f"{x:.3f}" if math.isfinite(x) else "n/a"
                colour = "white" if math.isfinite(x) and abs(x) > 0.6 else "black"
                ax.text(c, r, text, ha="center", va="center", fontsize=10, color=colour)
        ax.set_xticks(range(n))
        ax.set_yticks(range(n))
        ax.set_xticklabels(names)
        ax.set_yticklabels(names)
        fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04, label="correlation")
    lines = []
    for m, name in enumerate(names):
        est, err, unit = fit["estimates"][m], fit["std_error"][m], fit["units"][m]
        line = f"{name} = {est:.6g}" if math.isfinite(est) else f"{name} = n/a"
        if math.isfinite(err):
            line += f" $\\pm$ {err:.3g}"
        if unit:
            line += f" {unit}"
        if fit["truth"][m] is not None:
            line += f" (truth {fit['truth'][m]:.6g})"
        lines.append(line)
    fig.suptitle(f"{wrap(title)}\ncorrelation of the estimates\n" + wrap("; ".join(lines)[:300], 100),
                 fontsize=8)
    fig.tight_layout()
    return fig


def draw_all(d, model, fit, title):
    # Imported here, so that a bad file is reported without the import's cost.
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return [
        ("forces_time.png", lambda: draw_time(plt, d, model, fit, title)),
        ("forces_spectrum.png", lambda: draw_spectrum(plt, d, model, fit, title)),
        ("transfer.png", lambda: draw_transfer(plt, d, model, fit, title)),
        ("cost_history.png", lambda: draw_cost(plt, fit, title)),
        ("correlation.png", lambda: draw_correlation(plt, fit, title)),
    ], plt



def main(argv):
    parser = argparse.ArgumentParser(prog="plot_fit.py", description=__doc__.split("\n")[0])
    parser.add_argument("dataset", help="railid-dataset/1 file")
    parser.add_argument("fit", help="railid-fit/1 file (model.json beside it)")
    parser.add_argument("--out", required=True, help="folder for the PNGs")
    args = parser.parse_args(argv[1:])  # exits 2 on bad options
    model_path = os.path.join(os.path.dirname(os.path.abspath(args.fit)), "model.json")
    try:
        if os.path.exists(args.out) and not os.path.isdir(args.out):
            raise BadInput(args.out, "--out: not a folder: expected a folder for the PNGs")
        for name in FIGURES:
            target = os.path.join(args.out, name)
            for source in (args.dataset, args.fit, model_path):
                if (os.path.exists(target) and os.path.exists(source)
                        and os.path.samefile(target, source)):
                    raise BadInput(source, f"--out: {target} is an input file: refusing to "
                                           "overwrite it")
        dataset = load_dataset(args.dataset)
        fit = load_fit(args.fit)
        model = load_model(model_path, dataset)
        fit["stages"] = load_stages(model_path, len(fit["cost_history"]))
    except BadInput as e:
        sys.stderr.write(f"{PROG}: {e.path}: {e}\n")
        return 2
    try:
        title = os.path.basename(args.dataset)
        if dataset["description"]:
            title = f"{title}: {dataset['description']}"
            if len(title) > 170:  # three lines of the wrapped title at most
                title = title[:167] + "..."
        figures, plt = draw_all(dataset, model, fit, title)
        write_all(figures, plt, args.out, prefix=".plot_fit_")
    except OSError as e:
        sys.stderr.write(f"{PROG}: {args.out}: cannot write the figures: {e.strerror or e}\n")
        return 3
    except Exception as e:  # a failure while drawing: not the user's input
        sys.stderr.write(f"{PROG}: {args.out}: cannot draw the figures: {e!r}\n")
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
