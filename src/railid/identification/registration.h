// SPDX-License-Identifier: MIT
// Registration of a force record against its irregularity profile
// (docs/identification.md, "Registration and speed"). The profile and the
// forces are positioned by different systems (odometer, GPS, markers), so a
// measured pair is off by an offset dx (0.1 - 5 m) and a speed error (~1 %).
// Both enter the wheel inputs r(x0 + v t + L_j - dx); the record residual's
// basin in them is a few centimetres wide (the P2 band's wavelengths are
// 0.5 - 2 m), so a fit that frees them starts from this coarse search:
//
//   for each trial speed v_c on a grid, the model record M at dx = 0 and the
//   cross-correlation with the measured record D over the lags tau of
//   |dx| <= range, in the residual's band and summed over the four wheels,
//     C(tau) = Re sum_i sum_k D_i[k] conj(M_i[k]) e^{i 2 pi f_k tau},
//   (the model shifted by dx = v_c tau is M_i[k] e^{-i 2 pi f_k tau}), by
//   one inverse FFT on a lag grid of a quarter sample; the best (v_c, tau).
//
// The speed grid is fine enough that the profile drifts by at most a
// quarter of the dominant wavelength over the record: step = 1 / (4 f_c T),
// f_c the power-weighted mean frequency of the measured band, T the record's
// length. Replacing the model by the model shifted to the best lag lowers
// the residual sum of squares by 2 (C(tau*) - C(0)); under correct
// registration that drop, for the best of N trial lags, exceeds
// 2 sigma^2 x only with probability <= N e^{-x/2} (chi^2 with 1 degree of
// freedom, Bonferroni), which is the misregistration test of a fit that
// does not free dx or v.
#ifndef RAILID_IDENTIFICATION_REGISTRATION_H_
#define RAILID_IDENTIFICATION_REGISTRATION_H_

#include <array>
#include <string>

#include "railid/identification/record_residual.h"
#include "railid/params/parameters.h"

namespace railid {

struct RegistrationOptions {
  /// Offsets searched, relative to base_offset_m: [lower, upper] [m] (a fit
  /// passes the bounds of dx_irregularity; no offset search: {0, 0}).
  std::array<double, 2> offset_m{-kProfileOffsetRange, kProfileOffsetRange};
  /// The offset the searched offsets are relative to [m] (a fit's estimate).
  double base_offset_m = 0.0;
  /// Speeds searched: [lower, upper] [m/s] (a fit passes the bounds of v; no
  /// speed search: lower = upper = the dataset's v).
  std::array<double, 2> speed{0.0, 0.0};
  /// Lag grid points per record sample [-].
  int lag_oversampling = 4;
  /// Speed step as a fraction of 1 / (f_c T) [-].
  double speed_step = 0.25;
  /// Most trial speeds (a coarser step beyond; reported) [-].
  int max_speeds = 601;
  /// False-alarm probability of the misregistration test [-].
  double false_alarm = 1e-3;
  void Validate() const;  ///< RAILID_CHECK: the caller builds it
};

struct RegistrationSearch {
  double speed = 0.0;     ///< best trial speed [m/s]
  double offset_m = 0.0;  ///< best offset (absolute), between lags [m]
  double correlation = 0.0;       ///< normalised C at the best point [-]
  double correlation_zero = 0.0;  ///< at p.v and the base offset [-]
  /// 2 (C(best) - C(p.v, base offset)): the drop in the residual sum of
  /// squares a shift alone would bring, in residual units [N^2].
  double improvement = 0.0;
  int speeds = 0;  ///< trial speeds evaluated
  int lags = 0;    ///< trial lags per speed within the offset range
  double speed_step = 0.0;  ///< of the grid [m/s]
  /// The test: improvement > 2 sigma^2 ln(speeds lags / false_alarm) and the
  /// best point at least one grid step from (v, 0) (Misregistered()).
  bool significant = false;
};

/// The coarse search above at the parameters p (their v is the dataset's;
/// options.speed the trial range). Trial speeds whose model is undefined
/// are skipped. `sigma` is the residual noise level for the test [N] (0:
/// no test).
RegistrationSearch SearchRegistration(const RecordResidual& residual,
                                      const Parameters<double>& p,
                                      double sigma,
                                      const RegistrationOptions& options);

/// One line for the user: where the record matches the profile best and
/// which --free names to use ("dx_irregularity", "v"), or "" when not
/// significant.
std::string DescribeMisregistration(const RegistrationSearch& search,
                                    double dataset_speed);

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_REGISTRATION_H_
