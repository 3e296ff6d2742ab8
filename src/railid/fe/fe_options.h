// SPDX-License-Identifier: MIT
// Options of the finite-element engine and the discretisation they give
// (docs/fe-engine.md):
//
//   mesh       h <= lambda_min / elements_per_wavelength, lambda_min the
//              shortest length scale 2 pi / max |lambda_j| of the moving-load
//              field up to f_max (ShortestBendingWavelength); discrete
//              supports: h = a / m with the smallest m that satisfies it;
//   time step  average-acceleration Newmark has no amplitude error and a
//              relative period error (w dt)^2 / 12, so
//              dt <= sqrt(12 period_error) / (2 pi f_max), rounded down to
//              1 / (substeps f_s);
//   window     absorber | margin | vehicle (+ one cell) | margin | absorber,
//              margin >= 12 / beta (the static field has decayed by e^-12),
//              absorber damping rising as x^2 to c_max = 3 A rhoA (c_g + v)
//              / L_abs so that the fastest wave (group velocity c_g at
//              f_max) comes back through a zone attenuated by e^-A.
#ifndef RAILID_FE_FE_OPTIONS_H_
#define RAILID_FE_FE_OPTIONS_H_

#include <cstddef>
#include <functional>
#include <limits>

#include "railid/fe/fe_support.h"
#include "railid/params/parameters.h"

namespace railid {

enum class FeContactLaw {
  kLinear,  ///< the paper's linearised Hertz spring sH and damper kH
  kHertz,   ///< F = C_H delta^{3/2} (+ kH delta') for delta > 0, else 0
};

/// "linear" or "hertz".
const char* ToString(FeContactLaw law);

/// Where a run is, for progress reports: times since the start of the run
/// (the static start before the lead-in) [s].
struct FeProgress {
  double simulated = 0.0;  ///< time simulated so far [s]
  double total = 0.0;      ///< lead-in + record + lead-out [s]
  double lead_in = 0.0;    ///< the first sample is at this time [s]
  long steps = 0;          ///< time steps so far
};

struct FeOptions {
  double sample_rate = 2048.0;  ///< record sample rate f_s [Hz]
  std::size_t samples = 20480;  ///< record length (>= 2)
  /// FE run before the first sample [s]; NaN: ln(1 / lead_in_tolerance)
  /// over the decay rate of the least-damped mode (RequiredLeadIn).
  double lead_in = std::numeric_limits<double>::quiet_NaN();
  /// Start-up transient left at the first sample, relative to its size at
  /// the static start [-].
  double lead_in_tolerance = 1e-3;
  /// Anti-aliasing: the taper of SynthesizeRecord (1 up to
  /// kRecordExactFraction f_s/2, 0 from f_s/2); false: the instantaneous
  /// values at the sample times.
  bool anti_aliasing = true;
  /// Input: r under each wheel is sampled at this multiple p of f_s and
  /// band-limited to p f_s / 2 (FFT interpolation) before the time steps
  /// read it, which is the input the exact engine sees with
  /// SynthesisOptions::oversampling = p; 0: r(x) itself at every step (a
  /// sampled profile is then linear between its points). Rounds the
  /// substeps up to a multiple of p.
  int irregularity_oversampling = 2;
  /// Highest frequency of interest f_max [Hz]; NaN: f_s / 2.
  double max_frequency = std::numeric_limits<double>::quiet_NaN();
  /// Mesh rule: elements per shortest wavelength up to f_max [-].
  double elements_per_wavelength = 10.0;
  /// Element size instead of the mesh rule [m] (discrete: reduced to
  /// divide the sleeper spacing); NaN: the rule.
  double element_size = std::numeric_limits<double>::quiet_NaN();
  /// Time-step rule: relative period error (2 pi f_max dt)^2 / 12 [-].
  double period_error = 1e-3;
  /// Time steps per record sample instead of the rule (0: the rule).
  int substeps = 0;
  /// Track beyond the outer wheels before an absorber [m]; NaN:
  /// max(10 m, 12 / beta) with beta of the static support stiffness.
  double margin = std::numeric_limits<double>::quiet_NaN();
  /// Length of each absorbing end zone [m].
  double absorber_length = 30.0;
  /// Amplitude attenuation e^-A of the fastest wave in and out of a zone.
  double absorber_attenuation = 15.0;
  /// Wheel-rail contact law.
  FeContactLaw contact = FeContactLaw::kLinear;
  /// Called at the start, every kFeProgressSteps time steps and at the end
  /// of the run (may be empty).
  std::function<void(const FeProgress&)> progress;
};

/// Time steps between two calls of FeOptions::progress.
inline constexpr long kFeProgressSteps = 512;

/// What the rules gave.
struct FeDiscretisation {
  double max_frequency = 0.0;        ///< f_max [Hz]
  double shortest_wavelength = 0.0;  ///< lambda_min at f_max [m]
  double element_size = 0.0;         ///< h [m]
  int elements_per_cell = 1;         ///< m (discrete: elements per bay)
  double time_step = 0.0;            ///< dt [s]
  int substeps = 1;                  ///< dt = 1 / (substeps f_s)
  double margin = 0.0;               ///< [m]
  double absorber_length = 0.0;      ///< [m]
  double absorber_damping = 0.0;     ///< peak added damping [N s/m^2]
  FeContactLaw contact = FeContactLaw::kLinear;
};

/// Applies the rules (RAILID_CHECKs the options: they are not user input
/// except through `identify simulate`, which validates its own).
FeDiscretisation PlanFeDiscretisation(const Parameters<double>& p,
                                      const FeSupport& support,
                                      const FeOptions& options);

}  // namespace railid

#endif  // RAILID_FE_FE_OPTIONS_H_
