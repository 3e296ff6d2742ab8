// SPDX-License-Identifier: MIT
// The continuous damped Winkler foundation (s, k per metre; the paper's
// track) that is equivalent to the FE engine's discrete supports
// (fe_support.h: rail pad k_p, c_p - sleeper m_s - ballast k_b, c_b with
// mass m_b - subgrade k_f, c_f, every a metres). docs/identification.md,
// "Records from the finite-element engine: model mismatch".
//
// A rail seat transmits to the rail the dynamic stiffness
//   K(w) = [1/(k_p + i w c_p) + 1/Z_s(w)]^-1,
//   Z_s  = -w^2 m_s + [1/(k_b + i w c_b) + 1/(k_f + i w c_f - w^2 m_b)]^-1
// (pad in series with the sleeper, which rests on the ballast spring in
// series with the ballast mass on the subgrade: the layered track of
// Knothe & Grassie 1993 and Zhai 2004/2009 without the shear
// coupling of neighbouring ballast masses). Smeared over the spacing, the
// rail sees Z(w) = K(w) / a per metre, the continuous layer that the paper's
// s + i w k stands for (valid while the rail's bending wavelength is long
// against a: 2 pi / beta = 5.4 m here, a = 0.6 m). So
//   s_eq(f) = Re Z(2 pi f),   k_eq(f) = Im Z(2 pi f) / (2 pi f),
// whose static limit is the series stiffness of pad, ballast and subgrade
// per spacing (Esveld, Modern Railway Track 2001; Zhai 2004),
//   s_0 = 1 / (a (1/k_p + 1/k_b + 1/k_f)),   k_0 = a s_0^2 sum c_j / k_j^2.
#ifndef RAILID_FE_FE_EQUIVALENT_H_
#define RAILID_FE_FE_EQUIVALENT_H_

#include <complex>
#include <vector>

#include "railid/fe/fe_support.h"

namespace railid {

/// A continuous foundation per metre of track (both rails).
struct EquivalentSupport {
  double s = 0.0;  ///< stiffness [N/m^2]
  double k = 0.0;  ///< viscous damping [N s/m^2]
};

/// K(w) of one rail seat (both rails of one sleeper) at `frequency_hz` [N/m].
std::complex<double> RailSeatDynamicStiffness(const RailSeatValues& seat,
                                              double frequency_hz);

/// The static limit s_0, k_0 (series pad-ballast-subgrade per spacing).
EquivalentSupport StaticEquivalentSupport(const RailSeatValues& seat,
                                          double spacing);

/// s_eq(f), k_eq(f) of the smeared seat at f > 0 [Hz] (f = 0: the static
/// limit).
EquivalentSupport EquivalentSupportAt(const RailSeatValues& seat,
                                      double spacing,
                                      double frequency_hz);

/// The constant s, k that best represent Z(w) in the weighted least-squares
/// sense min sum_f w_f |Z(w_f) - s - i w_f k|^2 (w_f >= 0, e.g. a fit's
/// sensitivity to s per frequency, residual_diagnostics.h):
///   s = sum w Re Z / sum w,   k = sum w w_f Im Z / sum w w_f^2.
/// Inputs of equal length with a positive total weight (RAILID_CHECK).
EquivalentSupport WeightedEquivalentSupport(
    const RailSeatValues& seat,
    double spacing,
    const std::vector<double>& frequency_hz,
    const std::vector<double>& weight);

}  // namespace railid

#endif  // RAILID_FE_FE_EQUIVALENT_H_
