// SPDX-License-Identifier: MIT
// Forced-response quantities: rms values as exact PSD integrals of the
// moving-frame transfer functions (docs/design.md, "Wheel forces and ride").
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "railid/core/constants.h"
#include "railid/coupled/characteristic.h"
#include "railid/design/quantities.h"
#include "railid/design/quantity_functions.h"
#include "railid/response/fast_frf.h"
#include "railid/response/frf.h"

namespace railid {
namespace {

// Second-order section 1 + s/(Q w0) + s^2/w0^2 at s = i 2 pi f.
std::complex<double> Quadratic(double f_hz, double f0_hz, double q) {
  const std::complex<double> s(0.0, f_hz / f0_hz);  // s / w0
  return 1.0 + s / q + s * s;
}

// The log-spaced grid f_k over the band and Simpson weights in u = ln f
// (int g df = int g f du), so that a resonance at f gets points in
// proportion to f (its half-power width is 2 zeta f).
bool Grid(const QuantitySpec& spec,
          double v,
          std::vector<double>* f,
          std::vector<double>* weight,
          std::string* why) {
  // Wavelength band lambda -> time frequency f = v / lambda.
  const double lo = std::max(spec.band_hz[0], v / spec.wavelength_max);
  const double hi = std::min(spec.band_hz[1], v / spec.wavelength_min);
  if (!(lo > 0.0 && lo < hi)) {
    *why = "empty frequency band (the wavelength band maps to " +
           std::to_string(v / spec.wavelength_max) + ".." +
           std::to_string(v / spec.wavelength_min) + " Hz)";
    return false;
  }
  const int n = spec.points % 2 == 1 ? spec.points : spec.points + 1;
  const double h = std::log(hi / lo) / (n - 1);
  f->resize(n);
  weight->resize(n);
  for (int k = 0; k < n; ++k) {
    (*f)[k] = lo * std::exp(h * k);
    const double simpson = (k == 0 || k == n - 1) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    (*weight)[k] = simpson * h / 3.0 * (*f)[k];
  }
  return true;
}

}  // namespace

double WbWeighting(double frequency_hz) {
  // ISO 8041 / ISO 2631-4 (used by EN 12299): H = H_h H_l H_t H_s K with
  //   H_h = s^2 / (s^2 + w1 s / Q1 + w1^2), H_l = w2^2 / (s^2 + ...),
  //   H_t = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2),
  //   H_s = (s^2 + w5 s / Q5 + w5^2) / (s^2 + w6 s / Q6 + w6^2).
  const double f = frequency_hz;
  const double q1 = 1.0 / std::sqrt(2.0);
  const std::complex<double> s1(0.0, f / 0.4);
  const std::complex<double> high = s1 * s1 / Quadratic(f, 0.4, q1);
  const std::complex<double> low = 1.0 / Quadratic(f, 100.0, q1);
  const std::complex<double> transition =
      (1.0 + std::complex<double>(0.0, f / 16.0)) / Quadratic(f, 16.0, 0.55);
  const std::complex<double> step =
      Quadratic(f, 2.5, 0.9) * (2.5 * 2.5) / (Quadratic(f, 4.0, 0.95) * 16.0);
  return 1.024 * std::abs(high * low * transition * step);
}

double TimeFrequencyPsd(const QuantitySpec& spec, double v, double f_hz) {
  // sigma^2 = int S(Omega) dOmega with Omega = 2 pi f / v, dOmega = 2 pi/v df.
  const double omega = 2.0 * kPi * f_hz / v;
  return spec.psd_scale * 2.0 * kPi / v * IrregularityPsd(spec.spectrum, omega);
}

bool WheelForceVariances(const QuantitySpec& spec,
                         const Parameters<double>& p,
                         std::array<double, 4>* variance,
                         std::string* why) {
  std::vector<double> f, weight;
  if (!Grid(spec, p.v, &f, &weight, why)) return false;
  const ContactForceEvaluator evaluator(BuildCoupledModel(p));
  std::vector<Eigen::Vector4cd> H;
  if (!evaluator.EvaluateSingleInputSweep(f, &H)) {
    *why = "the contact-force transfer failed (track roots not valid)";
    return false;
  }
  variance->fill(0.0);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double s = weight[k] * TimeFrequencyPsd(spec, p.v, f[k]);
    for (int i = 0; i < 4; ++i) (*variance)[i] += std::norm(H[k](i)) * s;
  }
  return true;
}

bool CarbodyAccelerationVariances(const QuantitySpec& spec,
                                  const Parameters<double>& p,
                                  std::array<double, 3>* variance,
                                  std::string* why) {
  std::vector<double> f, weight;
  if (!Grid(spec, p.v, &f, &weight, why)) return false;
  const CoupledModel model = BuildCoupledModel(p);
  const Eigen::Matrix<double, 6, kVehicleDofs> points = BodyPointMap(p);
  variance->fill(0.0);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const FrequencyResponse r = ComputeFrequencyResponse(model, f[k]);
    if (!r.ok) {
      *why = "the frequency response failed at " + std::to_string(f[k]) +
             " Hz (track roots not valid)";
      return false;
    }
    // Acceleration = (i Omega)^2 times the displacement amplitude; the
    // carbody points above the bogies are z5, z6 of eq. (1).
    const double omega2 = std::pow(2.0 * kPi * f[k], 2);
    const std::complex<double> a[3] = {
        -omega2 * r.coordinates(kCarbodyZ),
        -omega2 * points.row(4).cast<std::complex<double>>().dot(r.coordinates),
        -omega2 *
            points.row(5).cast<std::complex<double>>().dot(r.coordinates)};
    double s = weight[k] * TimeFrequencyPsd(spec, p.v, f[k]);
    if (spec.wb_weighting) s *= std::pow(WbWeighting(f[k]), 2);
    for (int i = 0; i < 3; ++i) (*variance)[i] += std::norm(a[i]) * s;
  }
  return true;
}

bool WheelForceRmsAt(const QuantityAt& at, double* value, std::string* why) {
  std::array<double, 4> var{};
  if (!WheelForceVariances(at.spec, at.p, &var, why)) return false;
  // wheel_force_rms: sqrt of the mean variance; wheel_force_max_rms: the
  // largest wheel's rms.
  *value = at.spec.kind == QuantityKind::kWheelForceRms
               ? std::sqrt((var[0] + var[1] + var[2] + var[3]) / 4.0)
               : std::sqrt(*std::max_element(var.begin(), var.end()));
  return true;
}

bool CarbodyAccelerationRmsAt(const QuantityAt& at,
                              double* value,
                              std::string* why) {
  std::array<double, 3> var{};
  if (!CarbodyAccelerationVariances(at.spec, at.p, &var, why)) return false;
  const int pick = static_cast<int>(at.spec.position);
  *value = pick < 3 ? std::sqrt(var[pick])
                    : std::sqrt(*std::max_element(var.begin(), var.end()));
  return true;
}

}  // namespace railid
