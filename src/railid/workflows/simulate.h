// SPDX-License-Identifier: MIT
// `identify simulate` as a library call: parameters and an irregularity in,
// a railid-dataset/1 record out (exact engine: record.h; or the
// finite-element engine: fe/fe_record.h), with seeded measurement noise and
// the dataset's truth and fit blocks. Deterministic: the same inputs give
// the same dataset bit for bit.
#ifndef RAILID_WORKFLOWS_SIMULATE_H_
#define RAILID_WORKFLOWS_SIMULATE_H_

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "railid/data/dataset.h"
#include "railid/fe/fe_options.h"
#include "railid/fe/fe_record.h"
#include "railid/fe/fe_support.h"
#include "railid/irregularity/irregularity.h"
#include "railid/params/parameters.h"
#include "railid/response/record.h"

namespace railid {

/// Which engine makes the record.
enum class SimulationEngine {
  kExact,  ///< frequency domain, exact for the paper's model (record.h)
  kFe,     ///< finite-element track, time domain (fe/fe_record.h)
};

/// What the rail is before a sampled profile's first point when the lead-in
/// reaches behind it.
enum class BeforeProfile {
  kZero,    ///< r = 0 (smooth rail), as a time-domain run from rest sees it
  kRefuse,  ///< InputError naming the shortfall in metres
};

/// Options of Simulate. Validate() names a bad option by its field
/// (InputError::where() == "sample_rate"); the command line maps fields to
/// its flags.
struct SimulateOptions {
  SimulationEngine engine = SimulationEngine::kExact;  ///< the engine
  /// FE only: the track support (nullopt: continuous, the parameter set's
  /// s and k); InputError at "fe_support" with the exact engine.
  std::optional<FeSupport> fe_support;
  /// FE only: the contact law (InputError at "fe_contact" with the exact
  /// engine when not linear).
  FeContactLaw fe_contact = FeContactLaw::kLinear;
  double duration = 10.0;       ///< record length T [s]; n = round(T f_s)
  double sample_rate = 2048.0;  ///< f_s [Hz]
  /// Carbody centre at the first sample [m]; nullopt: the earliest position
  /// whose lead-in the irregularity covers (a sampled profile), or the one
  /// whose lead-in starts at x = 0 (a generator spec).
  std::optional<double> x0;
  /// Noise standard deviation: absolute [N] ...
  double noise_sigma = 0.0;
  /// ... or relative to the rms of the dynamic force over all channels [-]
  /// (used when > 0; then noise_sigma must be 0).
  double noise_relative = 0.0;
  uint64_t noise_seed = 1;  ///< seed of the noise (AddGaussianNoise)
  /// A sampled profile that starts after the lead-in does (an explicit x0).
  BeforeProfile before = BeforeProfile::kZero;
  int oversampling = 2;             ///< SynthesisOptions::oversampling
  double lead_in_tolerance = 1e-8;  ///< RequiredLeadIn tolerance
  /// Grid of a generated profile [m]; NaN: v / (oversampling f_s), one
  /// point per internal time step.
  double profile_dx = std::numeric_limits<double>::quiet_NaN();
  /// Generated profiles are stored rounded to this [m] (the record is made
  /// from the rounded profile, so the dataset is self-consistent).
  double profile_resolution = 1e-10;
  /// Forces are stored rounded to this [N].
  double force_resolution = 1e-3;
  std::string description;        ///< the dataset's description
  std::vector<std::string> free;  ///< fit block's free set (empty: none)
  std::optional<std::array<double, 2>> band_hz;  ///< fit block's band [Hz]
  /// Parameters written as truth (paper names; empty: s, k, sH, kH).
  std::vector<std::string> truth;
  /// FE only: FeOptions::progress (may be empty).
  std::function<void(const FeProgress&)> fe_progress;

  /// Throws InputError("", FIELD, ...) for the first bad field: sample_rate
  /// in (0, 1e7] Hz, duration > 0 s with 2..5e7 samples, noise_sigma >= 0 N,
  /// noise_relative in [0, 10] and not both, oversampling 1..16, finite x0,
  /// profile_dx > 0 m (or NaN), free and truth paper names, band_hz
  /// 0 <= lo < hi, and fe_support / fe_contact only with the FE engine.
  void Validate() const;
};

struct SimulationResult {
  Dataset dataset;
  LeadIn lead_in;
  std::size_t fft_size = 0;
  int frf_evaluations = 0;
  double dynamic_rms = 0.0;    ///< rms of the noise-free dynamic force [N]
  double noise_sigma = 0.0;    ///< noise actually added [N]
  std::array<double, 2> span;  ///< irregularity positions used [m]
  /// Lead-in metres set to r = 0 before a sampled profile (BeforeProfile).
  double zero_filled_m = 0.0;
  /// Smallest contact force of the noise-free record (both engines); < 0:
  /// tensile, where the linear contact is invalid (the dataset's generator
  /// block then says so: GeneratorInfo::tensile_contact).
  ContactMinimum min_contact;
  std::vector<std::string> notes;  ///< for the user (stderr)
  /// FE engine: the run's account (its force arrays are left empty).
  std::optional<FeRecord> fe;
};

/// Validates the options (SimulateOptions::Validate; a generated profile
/// needing more than 2e8 points: InputError at "profile_dx"),
/// requires v > 0 and a stable system (InputError at "/v" of params_file),
/// checks that a sampled profile covers the span from the lead-in's start
/// (or fills it with r = 0: options.before) to the leading wheel at the last
/// sample (InputError at `irregularity_file` "/values" naming the shortfall
/// in metres), and synthesises the record. The FE engine's span is shorter:
/// its lead-in is FeLeadIn (static start, tolerance 1e-3) instead of
/// RequiredLeadIn's.
SimulationResult Simulate(const Parameters<double>& params,
                          const std::string& params_file,
                          const IrregularityInput& irregularity,
                          const std::string& irregularity_file,
                          const SimulateOptions& options);

}  // namespace railid

#endif  // RAILID_WORKFLOWS_SIMULATE_H_
