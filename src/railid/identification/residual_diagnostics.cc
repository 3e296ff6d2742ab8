// SPDX-License-Identifier: MIT
#include "railid/identification/residual_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "railid/core/check.h"
#include "railid/numerics/any_size_fft.h"

namespace railid {
namespace {

constexpr double kLn2 = 0.6931471805599453;

std::string Format(const char* format,
                   double a,
                   double b = 0.0,
                   double c = 0.0,
                   double d = 0.0) {
  char text[256];
  std::snprintf(text, sizeof(text), format, a, b, c, d);
  return text;
}

// Mean of |e|^2 under white noise estimated from the median: for an
// exponential distribution median = mean ln 2 (robust against the lines and
// bumps of a mismatch).
double NoiseLevel(std::vector<double> power) {
  RAILID_CHECK(!power.empty(), "no bins");
  auto middle = power.begin() + power.size() / 2;
  std::nth_element(power.begin(), middle, power.end());
  return *middle / kLn2;
}

// x with (1 + x) exp(-x) = p (the tail of a sum of two exponential(1)), by
// bisection on the decreasing tail.
double TwoBinThreshold(double p) {
  double lo = 0.0, hi = 200.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((1.0 + mid) * std::exp(-mid) > p ? lo : hi) = mid;
  }
  return hi;
}

// t > 1 with n (t - 1 - ln t) = level (Chernoff bound of a mean of n
// exponential(1) equal to exp(-level)).
double ChernoffThreshold(int n, double level) {
  double lo = 1.0, hi = 1.0 + 10.0 * level + 10.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (n * (mid - 1.0 - std::log(mid)) < level ? lo : hi) = mid;
  }
  return hi;
}

std::vector<double> Power(const std::vector<std::complex<double>>& e) {
  std::vector<double> p(e.size());
  for (std::size_t b = 0; b < e.size(); ++b) p[b] = std::norm(e[b]);
  return p;
}

// [first, last) bin ranges of width ratio >= band_ratio and >= min_bins
// bins; a short tail joins the last band.
std::vector<std::array<int, 2>> FlatnessBands(
    const ResidualSpectrum& s, const ResidualDiagnosticsOptions& o) {
  std::vector<std::array<int, 2>> bands;
  const int n = s.bins();
  for (int b = 0; b < n;) {
    int e = b + 1;
    while (e < n && (e - b < o.band_min_bins ||
                     s.frequency(e) < o.band_ratio * s.frequency(b)))
      ++e;
    if (e - b < o.band_min_bins && !bands.empty()) {
      bands.back()[1] = e;
    } else {
      bands.push_back({b, e});
    }
    b = e;
  }
  return bands;
}

void CheckFlatness(const ResidualSpectrum& s,
                   const std::array<std::vector<double>, 4>& power,
                   const ResidualDiagnosticsOptions& o,
                   ResidualDiagnostics* d) {
  const std::vector<std::array<int, 2>> bands = FlatnessBands(s, o);
  const double level =
      std::log(4.0 * static_cast<double>(bands.size()) / o.false_alarm);
  double worst = -1.0;
  for (int i = 0; i < 4; ++i) {
    for (const auto& band : bands) {
      const int n = band[1] - band[0];
      double sum = 0.0;
      for (int b = band[0]; b < band[1]; ++b) sum += power[i][b];
      BandCheck c;
      c.wheel = i;
      c.f_lo = s.frequency(band[0]);
      c.f_hi = s.frequency(band[1] - 1);
      c.bins = n;
      c.ratio = sum / n / (2.0 * d->noise_sigma[i] * d->noise_sigma[i]);
      c.threshold = ChernoffThreshold(n, level);
      if (c.ratio / c.threshold > worst) {
        worst = c.ratio / c.threshold;
        d->worst_band = c;
      }
    }
  }
  d->flat = d->worst_band.ratio < d->worst_band.threshold;
  if (!d->flat) {
    const BandCheck& c = d->worst_band;
    d->notes.push_back(
        Format("residual is not white: wheel %.0f carries %.3gx its noise "
               "level (median power / ln 2) in %.4g-%.4g Hz",
               c.wheel + 1,
               c.ratio,
               c.f_lo,
               c.f_hi) +
        Format(" (limit %.3g at false-alarm probability %.2g): the model "
               "does not explain the record there",
               c.threshold,
               o.false_alarm));
  }
}

void CheckLines(const ResidualSpectrum& s,
                const std::array<std::vector<double>, 4>& power,
                const ResidualDiagnosticsOptions& o,
                ResidualDiagnostics* d) {
  if (!(o.sleeper_spacing > 0.0) || !(s.speed > 0.0)) return;
  const double f1 = s.speed / o.sleeper_spacing;
  const double df = s.sample_rate / s.samples;
  std::vector<int> harmonics;
  for (int h = 1; h <= o.max_harmonics; ++h) {
    const double k = h * f1 / df - s.first_bin;  // fractional band index
    const int half = std::max(o.line_window_min_bins,
                              static_cast<int>(o.line_window * h * f1 / df));
    if (k - half - 3 >= 0.0 && k + half + 4 < s.bins()) harmonics.push_back(h);
  }
  if (harmonics.empty()) return;
  const double threshold = TwoBinThreshold(
      o.false_alarm / (4.0 * static_cast<double>(harmonics.size())));
  const LineCheck* strongest = nullptr;
  for (int h : harmonics) {
    const double k = h * f1 / df - s.first_bin;
    const int lo = static_cast<int>(std::floor(k));
    const int half = std::max(o.line_window_min_bins,
                              static_cast<int>(o.line_window * h * f1 / df));
    for (int i = 0; i < 4; ++i) {
      std::vector<double> local;
      for (int b = lo - half - 2; b <= lo + half + 3; ++b)
        if (b < lo - 2 || b > lo + 3) local.push_back(power[i][b]);
      LineCheck c;
      c.harmonic = h;
      c.frequency_hz = h * f1;
      c.wheel = i;
      c.ratio = (power[i][lo] + power[i][lo + 1]) / NoiseLevel(local);
      c.threshold = threshold;
      d->lines.push_back(c);
    }
  }
  for (const LineCheck& c : d->lines) {
    if (c.ratio >= c.threshold) {
      d->no_lines = false;
      if (strongest == nullptr || c.ratio > strongest->ratio) strongest = &c;
    }
  }
  if (strongest != nullptr) {
    int count = 0;
    for (const LineCheck& c : d->lines) count += c.ratio >= c.threshold;
    d->notes.push_back(
        Format("residual is not white: %.3gx the local noise level at "
               "%.4g Hz = %.0f v/a (sleeper passing, a = %.3g m)",
               strongest->ratio,
               strongest->frequency_hz,
               strongest->harmonic,
               o.sleeper_spacing) +
        Format(" on wheel %.0f; %.0f of %.0f line tests exceed the limit "
               "%.3g: the record carries the discrete support, the model "
               "does not",
               strongest->wheel + 1,
               count,
               static_cast<double>(d->lines.size()),
               threshold));
  }
}

void CheckPairs(const ResidualSpectrum& s,
                const std::array<std::vector<double>, 4>& power,
                const ResidualDiagnosticsOptions& o,
                ResidualDiagnostics* d) {
  // Lags on a grid 4x finer than the samples (the band bins zero-padded):
  // a delay between bins of the sample grid would lose up to 16 % of the
  // peak of a broadband residual, a quarter-sample grid < 1.5 %.
  constexpr int kLagRefinement = 4;
  const int n = kLagRefinement * s.samples;
  const int bins = s.bins();
  d->correlation_threshold =
      std::sqrt(std::log(6.0 * n / o.false_alarm) / bins);
  FftWorkspace fft;
  std::array<double, 4> energy{};
  for (int i = 0; i < 4; ++i)
    for (double p : power[i]) energy[i] += p;
  const PairCheck* strongest = nullptr;
  for (int a = 0; a < 4; ++a) {
    for (int b = a + 1; b < 4; ++b) {
      // c(m) = Re sum_k e_a[k] conj(e_b[k]) exp(i 2 pi k m / n): the
      // circular cross-correlation of the two band-limited residuals.
      std::vector<std::complex<double>> y(n, 0.0), c;
      for (int q = 0; q < bins; ++q)
        y[s.first_bin + q] = s.e[a][q] * std::conj(s.e[b][q]);
      fft.Inverse(y, &c);
      PairCheck pair;
      pair.wheel_a = a;
      pair.wheel_b = b;
      for (int m = 0; m < n; ++m) {
        const double rho =
            std::abs(n * c[m].real()) / std::sqrt(energy[a] * energy[b]);
        if (rho > pair.correlation) {
          pair.correlation = rho;
          pair.lag_s =
              (m <= n / 2 ? m : m - n) / (kLagRefinement * s.sample_rate);
        }
      }
      d->pairs.push_back(pair);
    }
  }
  for (const PairCheck& p : d->pairs) {
    if (p.correlation >= d->correlation_threshold) {
      d->independent = false;
      if (strongest == nullptr || p.correlation > strongest->correlation)
        strongest = &p;
    }
  }
  if (strongest != nullptr) {
    d->notes.push_back(
        Format("residuals of wheels %.0f and %.0f are correlated "
               "(|rho| = %.3g at a lag of %.4g s",
               strongest->wheel_a + 1,
               strongest->wheel_b + 1,
               strongest->correlation,
               strongest->lag_s) +
        Format("; limit %.3g for independent noise): a model error common "
               "to the wheels, not measurement noise",
               d->correlation_threshold));
  }
}

}  // namespace

ResidualSpectrum ResidualSpectrumAt(const RecordResidual& residual,
                                    const std::vector<double>& u) {
  RAILID_CHECK(static_cast<int>(u.size()) == residual.num_parameters(),
               u.size() << " unknowns");
  const ForceRecord& record = residual.dataset().record;
  ResidualSpectrum s;
  s.sample_rate = record.sample_rate;
  s.samples = static_cast<int>(record.size());
  s.speed = residual.dataset().params.v;
  // The residual's bins (record_residual.cc): k = ceil(f_lo n / fs) ..
  // floor(f_hi n / fs), k > 0, components wheel-major (re, im).
  const double n = s.samples;
  s.first_bin = std::max(
      1,
      static_cast<int>(std::ceil(residual.band_hz()[0] * n / s.sample_rate)));
  const int last =
      static_cast<int>(std::floor(residual.band_hz()[1] * n / s.sample_rate));
  const int bins = residual.num_residuals() / 8;
  RAILID_CHECK(
      last - s.first_bin + 1 == bins && 8 * bins == residual.num_residuals(),
      "residual layout: " << residual.num_residuals() << " components for bins "
                          << s.first_bin << ".." << last);
  std::vector<double> e(residual.num_residuals());
  RAILID_CHECK(residual.Evaluate(u.data(), e.data(), nullptr),
               "the model is not defined at the estimate");
  FftWorkspace fft;
  const double scale = std::sqrt(2.0 / n);
  for (int i = 0; i < 4; ++i) {
    std::vector<std::complex<double>> spectrum;
    fft.Forward(record.contact_force[i], &spectrum);
    for (int b = 0; b < bins; ++b) {
      s.e[i].emplace_back(e[2 * (i * bins + b)], e[2 * (i * bins + b) + 1]);
      s.measured[i].push_back(scale * spectrum[s.first_bin + b]);
    }
  }
  return s;
}

std::vector<double> SensitivitySpectrum(const RecordResidual& residual,
                                        const std::vector<double>& u,
                                        int parameter) {
  const int p = residual.num_parameters();
  RAILID_CHECK(
      static_cast<int>(u.size()) == p && parameter >= 0 && parameter < p,
      "parameter " << parameter << " of " << p);
  const int m = residual.num_residuals();
  const int bins = m / 8;
  std::vector<double> e(m), jacobian(static_cast<std::size_t>(m) * p);
  RAILID_CHECK(residual.Evaluate(u.data(), e.data(), jacobian.data()),
               "the model is not defined at u");
  // d/dp = d/du / (dp/du).
  const double slope = residual.free()[parameter].Slope(u[parameter]);
  std::vector<double> w(bins, 0.0);
  for (int i = 0; i < 4; ++i) {
    for (int b = 0; b < bins; ++b) {
      for (int c = 0; c < 2; ++c) {
        const double j = jacobian[(2 * (i * bins + b) + c) * p + parameter];
        w[b] += j * j / (slope * slope);
      }
    }
  }
  return w;
}

ResidualDiagnostics DiagnoseResidual(const ResidualSpectrum& s,
                                     const ResidualDiagnosticsOptions& o) {
  RAILID_CHECK(s.samples > 0 && o.false_alarm > 0.0 && o.false_alarm < 1.0,
               s.samples << " samples, false alarm " << o.false_alarm);
  ResidualDiagnostics d;
  d.false_alarm = o.false_alarm;
  d.sleeper_spacing = o.sleeper_spacing;
  if (s.bins() < 2 * o.band_min_bins) {
    // A short record or narrow band: a verdict would rest on too few bins.
    d.verdict = ModelVerdict::kNotTested;
    d.notes.push_back("the band holds " + std::to_string(s.bins()) +
                      " frequency bins, fewer than the " +
                      std::to_string(2 * o.band_min_bins) +
                      " the residual tests need; no model check");
    return d;
  }
  std::array<std::vector<double>, 4> power;
  for (int i = 0; i < 4; ++i) {
    RAILID_CHECK(static_cast<int>(s.e[i].size()) == s.bins(), "wheel " << i);
    power[i] = Power(s.e[i]);
    const double level = NoiseLevel(power[i]);
    d.noise_sigma[i] = std::sqrt(level / 2.0);
    double sum = 0.0, measured = 0.0;
    for (double p : power[i]) sum += p;
    d.residual_sigma[i] = std::sqrt(sum / (2.0 * s.bins()));
    for (const auto& x : s.measured[i]) measured += std::norm(x);
    d.unexplained_fraction[i] =
        s.measured[i].size() == s.e[i].size() && measured > 0.0
            ? sum / measured
            : std::numeric_limits<double>::quiet_NaN();
  }
  CheckFlatness(s, power, o, &d);
  CheckLines(s, power, o, &d);
  CheckPairs(s, power, o, &d);
  d.mismatch = !(d.flat && d.no_lines && d.independent);
  d.verdict = d.mismatch ? ModelVerdict::kModelMismatch
                         : ModelVerdict::kConsistentWithNoise;
  return d;
}

const char* ToString(ModelVerdict verdict) {
  switch (verdict) {
    case ModelVerdict::kNotTested:
      return "not tested";
    case ModelVerdict::kConsistentWithNoise:
      return "consistent with noise";
    case ModelVerdict::kModelMismatch:
      return "model mismatch";
  }
  return "?";
}

ResidualDiagnostics DiagnoseFit(const RecordResidual& residual,
                                const std::vector<double>& u,
                                const ResidualDiagnosticsOptions& options) {
  return DiagnoseResidual(ResidualSpectrumAt(residual, u), options);
}

}  // namespace railid
