// SPDX-License-Identifier: MIT
// Wheel-rail force records from the finite-element engine, with the record
// geometry of the exact engine (response/record.h): sample n at t = n / f_s,
// carbody centre at x0 + v t, wheel i at x0 + v t + L_i, total contact
// forces compression positive (docs/fe-engine.md).
//
// The run starts in the static equilibrium of the FE model (contact
// springs and the irregularity under the wheels included) one lead-in
// before the first sample: T_lead = ln(1 / tolerance) / |sigma|, sigma the
// decay rate of the least-damped mode (RequiredLeadIn), with tolerance
// 1e-3 by default (the static start leaves a transient no larger than the
// low-frequency response itself, so 1e-3 of it is below the engine's
// discretisation error; the exact engine's 1e-8 is for wrap-around).
// The input under each wheel is, by default, the exact engine's: r sampled
// at p f_s and band-limited (FeOptions::irregularity_oversampling). The
// forces at the internal steps dt = 1 / (substeps f_s) are filtered by the
// exact engine's anti-aliasing taper (1 up to kRecordExactFraction f_s/2, 0
// from f_s/2, C-infinity in between) and decimated, so both engines make
// the same kind of record.
#ifndef RAILID_FE_FE_RECORD_H_
#define RAILID_FE_FE_RECORD_H_

#include <array>
#include <vector>

#include "railid/fe/fe_engine.h"
#include "railid/fe/fe_options.h"
#include "railid/fe/fe_support.h"
#include "railid/irregularity/irregularity.h"
#include "railid/params/parameters.h"

namespace railid {

struct FeRecord {
  double sample_rate = 0.0;  ///< [Hz]
  double x0 = 0.0;           ///< carbody centre at the first sample [m]
  /// F_i of the FE model's static equilibrium on a smooth rail [N].
  std::array<double, 4> static_force{};
  std::array<std::vector<double>, 4> contact_force;  ///< total [N]
  std::array<std::vector<double>, 4> dynamic_force;  ///< total - static [N]
  /// Rail deflection under the wheels at the sample times (instantaneous,
  /// not filtered) [m].
  std::array<std::vector<double>, 4> rail_deflection;
  FeDiscretisation discretisation;
  double lead_in = 0.0;      ///< FE run before the first sample [s]
  long steps = 0;            ///< time steps in all
  int dofs = 0;              ///< track DOFs of the window
  double window_length = 0;  ///< [m]
  int factorisations = 0;    ///< of the effective track matrix
  int newton_failures = 0;   ///< Hertz steps without convergence
  /// Smallest instantaneous contact force of any wheel at any step [N].
  double min_contact_force = 0.0;
  /// Steps at which some wheel was out of contact (F = 0, Hertz only).
  long contact_loss_steps = 0;
};

/// The FE lead-in [s]: options.lead_in, or ln(1 / lead_in_tolerance) /
/// decay_rate with the decay rate of RequiredLeadIn (decay_rate > 0).
double FeLeadIn(const FeOptions& options, double decay_rate);

/// Positions the FE run reads r at: [x0 + L_4 - v T, x0 + v (t_last +
/// T_out) + L_1 + 1e-4 m], T the lead-in rounded up to whole samples, T_out
/// the taper's lead-out (as SynthesisLeadOut) [m].
std::array<double, 2> FeIrregularitySpan(const Parameters<double>& p,
                                         double x0,
                                         const FeOptions& options,
                                         double lead_in);

/// Runs the engine over the lead-in and the record. options.lead_in must be
/// set (FeLeadIn). RAILID_CHECKs the options.
FeRecord SimulateFe(const Parameters<double>& p,
                    const FeSupport& support,
                    const FeIrregularity& r,
                    double x0,
                    const FeOptions& options);

/// As above for a sampled profile, read as it declares and held past its
/// end: band-limited, the p f_s input grid of each wheel is one chirp-z
/// evaluation (BandLimitedProfile::Sample); with irregularity_oversampling
/// 0 each step reads BandLimitedProfile::Value (O(n) a read: slow).
FeRecord SimulateFe(const Parameters<double>& p,
                    const FeSupport& support,
                    const SampledProfile& profile,
                    double x0,
                    const FeOptions& options);

}  // namespace railid

#endif  // RAILID_FE_FE_RECORD_H_
