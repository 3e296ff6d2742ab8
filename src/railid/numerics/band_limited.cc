// SPDX-License-Identifier: MIT
#include "railid/numerics/band_limited.h"

#include <algorithm>
#include <cmath>

#include "railid/core/check.h"
#include "railid/core/constants.h"

namespace railid {
namespace {

// e^{i pi a n} for an integer n (exact as a double, |n| < 2^53). The
// product a n is formed with its rounding error (fma) and reduced modulo 2
// before the sine and cosine, so that phases of 1e10 rad keep ~1e-16 rad.
std::complex<double> Cis(double a, double n) {
  const double hi = a * n;
  const double lo = std::fma(a, n, -hi);
  const double reduced = hi - 2.0 * std::nearbyint(hi / 2.0);
  return std::polar(1.0, kPi * (reduced + lo));
}

}  // namespace

double SmoothSpectralStep(double f, double f_pass, double f_stop) {
  if (f <= f_pass) return 1.0;
  if (f >= f_stop) return 0.0;
  const double u = (f - f_pass) / (f_stop - f_pass);
  const double a = std::exp(-1.0 / u);
  const double b = std::exp(-1.0 / (1.0 - u));
  return b / (a + b);
}

std::size_t BandLimitedMargin(double pass_fraction) {
  RAILID_CHECK(pass_fraction > 0.0 && pass_fraction < 1.0,
               "pass fraction " << pass_fraction);
  return static_cast<std::size_t>(std::ceil(150.0 / (1.0 - pass_fraction)));
}

BandLimitedInterpolant::BandLimitedInterpolant(const std::vector<double>& y,
                                               double pass_fraction,
                                               std::size_t margin) {
  RAILID_CHECK(!y.empty() && pass_fraction > 0.0 && pass_fraction <= 1.0,
               "n " << y.size() << ", pass fraction " << pass_fraction);
  m_ = FiveSmoothSize(y.size() + margin);
  std::vector<double> padded(m_, 0.0);
  std::copy(y.begin(), y.end(), padded.begin());
  FftWorkspace fft;
  std::vector<std::complex<double>> Y;
  fft.Forward(padded, &Y);
  const double m = static_cast<double>(m_);
  c_.resize(Y.size());
  std::size_t last = 0;
  for (std::size_t q = 0; q < Y.size(); ++q) {
    const double f = static_cast<double>(q) / m;  // cycles per sample
    const double w = pass_fraction < 1.0
                         ? SmoothSpectralStep(f, pass_fraction / 2.0, 0.5)
                         : 1.0;
    // Bins 0 and (even m) m/2 are their own mirror images: weight 1; the
    // others stand for q and m - q.
    const bool self_mirror = q == 0 || 2 * q == m_;
    c_[q] = (self_mirror ? 1.0 : 2.0) * w * Y[q] / m;
    if (c_[q] != 0.0) last = q;
  }
  c_.resize(last + 1);  // bins the weight zeroes cost nothing below
}

void BandLimitedInterpolant::EvaluateDirect(double u,
                                            double* value,
                                            double* derivative) const {
  const double a = 2.0 * u / static_cast<double>(m_);
  double v = 0.0, d = 0.0;
  for (std::size_t q = 0; q < c_.size(); ++q) {
    const std::complex<double> term = c_[q] * Cis(a, static_cast<double>(q));
    v += term.real();
    // d/du e^{2 pi i q u / m} = (2 pi i q / m) e^{...}.
    d -= term.imag() * 2.0 * kPi * static_cast<double>(q) /
         static_cast<double>(m_);
  }
  if (value != nullptr) *value = v;
  if (derivative != nullptr) *derivative = d;
}

void BandLimitedInterpolant::Evaluate(double u0,
                                      double step,
                                      std::size_t count,
                                      double* value,
                                      double* derivative,
                                      FftWorkspace* workspace) const {
  if (count == 0) return;
  if (count <= 8) {
    for (std::size_t k = 0; k < count; ++k) {
      EvaluateDirect(u0 + static_cast<double>(k) * step,
                     value != nullptr ? value + k : nullptr,
                     derivative != nullptr ? derivative + k : nullptr);
    }
    return;
  }
  FftWorkspace local;
  FftWorkspace& fft = workspace != nullptr ? *workspace : local;
  // S_k = sum_q b_q e^{i theta q k}, b_q = c_q e^{2 pi i q u0 / m}, theta =
  // 2 pi step / m. With q k = (q^2 + k^2 - (k - q)^2) / 2 it is the chirp
  // e^{i theta k^2 / 2} times the convolution of b_q e^{i theta q^2 / 2}
  // with e^{-i theta d^2 / 2}, d = k - q in [-Q, K) (Rabiner, Schafer &
  // Rader 1969, eq. 9-11), done circularly at a length L >= K + Q so that
  // no two d share a bin.
  const std::size_t Q = c_.size() - 1;
  const std::size_t L = FiveSmoothSize(count + Q);
  const double m = static_cast<double>(m_);
  const double a0 = 2.0 * u0 / m;  // e^{2 pi i q u0 / m} = Cis(a0, q)
  const double s = step / m;       // e^{i theta n / 2} = Cis(s, n)
  std::vector<std::complex<double>> h(L, 0.0), H;
  for (std::size_t d = 0; d < count; ++d) {
    const double dd = static_cast<double>(d);
    h[d] = std::conj(Cis(s, dd * dd));
  }
  for (std::size_t d = 1; d <= Q; ++d) {
    const double dd = static_cast<double>(d);
    h[L - d] = std::conj(Cis(s, dd * dd));
  }
  fft.Forward(h, &H);
  std::vector<std::complex<double>> g(L), G, conv;
  const auto run = [&](bool derive, double* out) {
    std::fill(g.begin(), g.end(), 0.0);
    for (std::size_t q = 0; q <= Q; ++q) {
      const double qq = static_cast<double>(q);
      std::complex<double> b = c_[q] * Cis(a0, qq) * Cis(s, qq * qq);
      if (derive) b *= std::complex<double>(0.0, 2.0 * kPi * qq / m);
      g[q] = b;
    }
    fft.Forward(g, &G);
    for (std::size_t i = 0; i < L; ++i) G[i] *= H[i];
    fft.Inverse(G, &conv);
    for (std::size_t k = 0; k < count; ++k) {
      const double kk = static_cast<double>(k);
      out[k] = (Cis(s, kk * kk) * conv[k]).real();
    }
  };
  if (value != nullptr) run(false, value);
  if (derivative != nullptr) run(true, derivative);
}

}  // namespace railid
