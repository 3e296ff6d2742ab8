// SPDX-License-Identifier: MIT
// The registration search (registration.h).
#include "railid/identification/registration.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <cstdio>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/core/format.h"
#include "railid/response/record.h"

namespace railid {
namespace {

// Power-weighted mean frequency of the measured band [Hz].
double MeanFrequency(const RecordResidual& residual, double resolution) {
  const std::vector<double>& d = residual.measured_components();
  const std::vector<int>& bins = residual.band_bins();
  const std::size_t count = bins.size();
  double power = 0.0, moment = 0.0;
  for (int i = 0; i < 4; ++i) {
    for (std::size_t b = 0; b < count; ++b) {
      const double* c = &d[2 * (i * count + b)];
      const double w = c[0] * c[0] + c[1] * c[1];
      power += w;
      moment += w * bins[b] * resolution;
    }
  }
  return power > 0.0 ? moment / power : 0.0;
}

// C(tau_m) on the lag grid tau_m = m / (P resolution), m in [-lags, lags],
// for model components `model`: the inverse FFT of X[k] = sum_i D_i[k]
// conj(M_i[k]) placed at the band bins.
struct LagCorrelation {
  std::vector<double> c;  // index m + lags
  double model_norm2 = 0.0;
};

LagCorrelation Correlate(const RecordResidual& residual,
                         const std::vector<double>& model,
                         std::size_t fft_size,
                         int lags,
                         Eigen::FFT<double>* fft) {
  const std::vector<double>& d = residual.measured_components();
  const std::vector<int>& bins = residual.band_bins();
  const std::size_t count = bins.size();
  std::vector<std::complex<double>> x(fft_size, 0.0), y(fft_size);
  LagCorrelation out;
  for (int i = 0; i < 4; ++i) {
    for (std::size_t b = 0; b < count; ++b) {
      const std::size_t r = 2 * (i * count + b);
      const std::complex<double> D(d[r], d[r + 1]);
      const std::complex<double> M(model[r], model[r + 1]);
      x[bins[b]] += D * std::conj(M);
      out.model_norm2 += std::norm(M);
    }
  }
  // y_m = sum_k x_k e^{+i 2 pi k m / P}: Eigen's inverse, times P.
  fft->inv(y, x);
  const double scale = static_cast<double>(fft_size);
  out.c.resize(2 * lags + 1);
  for (int m = -lags; m <= lags; ++m) {
    const std::size_t q = m >= 0 ? m : fft_size + m;
    out.c[m + lags] = scale * y[q].real();
  }
  return out;
}

// Vertex of the parabola through (-1, a), (0, b), (1, c), in [-1/2, 1/2].
double ParabolaVertex(double a, double b, double c) {
  const double den = a - 2.0 * b + c;
  if (!(den < 0.0)) return 0.0;
  return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

}  // namespace

void RegistrationOptions::Validate() const {
  RAILID_CHECK(offset_m[0] <= 0.0 && offset_m[1] >= 0.0,
               "offset range " << offset_m[0] << " " << offset_m[1]);
  RAILID_CHECK(speed[0] > 0.0 && speed[0] <= speed[1],
               "speed range " << speed[0] << " " << speed[1]);
  RAILID_CHECK(lag_oversampling >= 1 && speed_step > 0.0 && max_speeds >= 1 &&
                   false_alarm > 0.0 && false_alarm < 1.0,
               "registration options");
}

RegistrationSearch SearchRegistration(const RecordResidual& residual,
                                      const Parameters<double>& p,
                                      double sigma,
                                      const RegistrationOptions& options) {
  options.Validate();
  const Dataset& dataset = residual.dataset();
  const double fs = dataset.record.sample_rate;
  const std::size_t n = dataset.record.size();
  const double resolution = fs / static_cast<double>(n);
  const double duration = static_cast<double>(n) / fs;
  const std::size_t fft_size =
      FastFftSize(static_cast<std::size_t>(options.lag_oversampling) * n);
  const double lag_step = 1.0 / (static_cast<double>(fft_size) * resolution);

  RegistrationSearch out;
  // The speed grid: includes the dataset's v (the reference of the test).
  const double v0 = p.v;
  const double f_c = MeanFrequency(residual, resolution);
  double step = f_c > 0.0 ? options.speed_step * v0 / (f_c * duration) : v0;
  const double below = v0 - options.speed[0], above = options.speed[1] - v0;
  if (below + above > 0.0 &&
      (below + above) / step + 1.0 > options.max_speeds)
    step = (below + above) / (options.max_speeds - 1);
  std::vector<double> speeds;
  for (int q = -static_cast<int>(std::floor(below / step + 1e-9)); ; ++q) {
    const double v = v0 + q * step;
    if (v > options.speed[1] + 1e-12 * v0) break;
    speeds.push_back(v);
  }
  out.speed_step = step;

  Eigen::FFT<double> fft;
  const double d_norm2 = [&] {
    double s = 0.0;
    for (double x : residual.measured_components()) s += x * x;
    return s;
  }();
  double best = -std::numeric_limits<double>::infinity();
  double c_zero = 0.0;
  for (double v : speeds) {
    std::vector<double> model;
    Parameters<double> trial = p;
    trial.v = v;
    if (!residual.ModelComponentsFor(trial, v, options.base_offset_m, &model))
      continue;
    ++out.speeds;
    // Lags of offsets dx = v tau inside the range, each side.
    const int lag_lo = static_cast<int>(std::floor(-options.offset_m[0] / (v * lag_step)));
    const int lag_hi = static_cast<int>(std::floor(options.offset_m[1] / (v * lag_step)));
    const int lags = std::max(lag_lo, lag_hi);
    out.lags = lag_lo + lag_hi + 1;
    const LagCorrelation c = Correlate(residual, model, fft_size, lags, &fft);
    const double norm = std::sqrt(d_norm2 * c.model_norm2);
    if (v == v0) {
      c_zero = c.c[lags];
      out.correlation_zero = norm > 0.0 ? c_zero / norm : 0.0;
    }
    for (int m = -lag_lo; m <= lag_hi; ++m) {
      if (c.c[m + lags] <= best) continue;
      best = c.c[m + lags];
      out.speed = v;
      out.correlation = norm > 0.0 ? best / norm : 0.0;
      const bool inner = m > -lags && m < lags;
      const double vertex =
          inner ? ParabolaVertex(c.c[m + lags - 1], best, c.c[m + lags + 1])
                : 0.0;
      out.offset_m = options.base_offset_m + v * lag_step * (m + vertex);
    }
  }
  out.improvement = 2.0 * (best - c_zero);
  const double trials = static_cast<double>(out.speeds) * out.lags;
  const bool moved =
      std::abs(out.offset_m - options.base_offset_m) >= out.speed * lag_step ||
                     std::abs(out.speed - v0) >= 0.5 * step;
  out.significant =
      sigma > 0.0 && moved && out.speeds > 0 &&
      out.improvement >
          2.0 * sigma * sigma * std::log(trials / options.false_alarm) &&
      out.improvement > 1e-6 * d_norm2;
  return out;
}

std::string DescribeMisregistration(const RegistrationSearch& search,
                                    double dataset_speed) {
  if (!search.significant) return "";
  const bool speed = std::abs(search.speed - dataset_speed) >=
                     0.5 * search.speed_step;
  char shift[64];
  std::snprintf(shift, sizeof shift, "%+.3f m", search.offset_m);
  return std::string("the record matches the irregularity better with the "
                     "profile moved by ") +
         shift +
         (speed ? " and v = " + FormatNumber(search.speed) + " m/s" : "") +
         " (residual sum of squares " + FormatNumber(search.improvement) +
         " N^2 lower): the profile and the forces look misregistered; fit "
         "with dx_irregularity" +
         (speed ? " and v" : "") + " free";
}

}  // namespace railid
