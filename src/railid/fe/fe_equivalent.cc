// SPDX-License-Identifier: MIT
#include "railid/fe/fe_equivalent.h"

#include <cmath>

#include "railid/core/check.h"
#include "railid/core/constants.h"

namespace railid {
namespace {

// Series connection of two impedances (fe_equivalent.h).
std::complex<double> Series(std::complex<double> a, std::complex<double> b) {
  return 1.0 / (1.0 / a + 1.0 / b);
}

}  // namespace

std::complex<double> RailSeatDynamicStiffness(const RailSeatValues& seat,
                                              double frequency_hz) {
  const double w = kTwoPi * frequency_hz;
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> subgrade = seat.subgrade_stiffness +
                                        i * w * seat.subgrade_damping -
                                        w * w * seat.ballast_mass;
  const std::complex<double> ballast =
      Series(seat.ballast_stiffness + i * w * seat.ballast_damping, subgrade);
  const std::complex<double> sleeper = -w * w * seat.sleeper_mass + ballast;
  return Series(seat.pad_stiffness + i * w * seat.pad_damping, sleeper);
}

EquivalentSupport StaticEquivalentSupport(const RailSeatValues& seat,
                                          double spacing) {
  RAILID_CHECK(spacing > 0.0, "spacing " << spacing);
  // 1/K = sum 1/(k_j + i w c_j) + O(w^2) = sum (1/k_j)(1 - i w c_j/k_j), so
  // K = K_0 (1 + i w K_0 sum c_j/k_j^2) + O(w^2).
  const double compliance = 1.0 / seat.pad_stiffness +
                            1.0 / seat.ballast_stiffness +
                            1.0 / seat.subgrade_stiffness;
  const double k0 = 1.0 / compliance;
  const double c0 =
      k0 * k0 *
      (seat.pad_damping / (seat.pad_stiffness * seat.pad_stiffness) +
       seat.ballast_damping /
           (seat.ballast_stiffness * seat.ballast_stiffness) +
       seat.subgrade_damping /
           (seat.subgrade_stiffness * seat.subgrade_stiffness));
  return {k0 / spacing, c0 / spacing};
}

EquivalentSupport EquivalentSupportAt(const RailSeatValues& seat,
                                      double spacing,
                                      double frequency_hz) {
  RAILID_CHECK(spacing > 0.0 && frequency_hz >= 0.0,
               "spacing " << spacing << ", f " << frequency_hz);
  if (frequency_hz == 0.0) return StaticEquivalentSupport(seat, spacing);
  const std::complex<double> z =
      RailSeatDynamicStiffness(seat, frequency_hz) / spacing;
  return {z.real(), z.imag() / (kTwoPi * frequency_hz)};
}

EquivalentSupport WeightedEquivalentSupport(
    const RailSeatValues& seat,
    double spacing,
    const std::vector<double>& frequency_hz,
    const std::vector<double>& weight) {
  RAILID_CHECK(frequency_hz.size() == weight.size() && spacing > 0.0,
               frequency_hz.size()
                   << " frequencies, " << weight.size() << " weights");
  double w_sum = 0.0, re_sum = 0.0, ww_sum = 0.0, im_sum = 0.0;
  for (std::size_t q = 0; q < weight.size(); ++q) {
    RAILID_CHECK(weight[q] >= 0.0 && frequency_hz[q] >= 0.0,
                 "weight " << weight[q] << " at " << frequency_hz[q] << " Hz");
    const double w = kTwoPi * frequency_hz[q];
    const std::complex<double> z =
        RailSeatDynamicStiffness(seat, frequency_hz[q]) / spacing;
    w_sum += weight[q];
    re_sum += weight[q] * z.real();
    ww_sum += weight[q] * w * w;
    im_sum += weight[q] * w * z.imag();
  }
  RAILID_CHECK(w_sum > 0.0 && ww_sum > 0.0, "no positive weight above 0 Hz");
  return {re_sum / w_sum, im_sum / ww_sum};
}

}  // namespace railid
