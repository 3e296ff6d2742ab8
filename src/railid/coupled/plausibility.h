// SPDX-License-Identifier: MIT
// Plausibility of a dataset before any work on it (`identify import`, `fit`,
// `profile`, `batch`; docs/import.md): is the record's level that of the
// parameter set's static wheel loads, and is the irregularity's size that of
// measured track? A factor near 1000 is named as the unit mistake it most
// likely is (kN for N, mm for m). The reference is the vehicle's weight, the
// sum of the static contact forces of eq. 18 by vertical equilibrium.
//
// The speed is checked against the record's spectrum: within a bogie,
// F1 - F2 vanishes at multiples of v / (L1 - L2) and F1 + F2 at the odd
// half-multiples (the wheelbase filter); the speed that puts those notches
// best is compared with the parameter set's, only when the notches are deep
// (a broadband irregularity) and the record long (docs/import.md).
#ifndef RAILID_COUPLED_PLAUSIBILITY_H_
#define RAILID_COUPLED_PLAUSIBILITY_H_

#include <cstddef>
#include <optional>
#include <string>

#include "railid/data/dataset.h"

namespace railid {

/// What looks wrong.
enum class PlausibilityProblem {
  kForcesInKiloNewtons,           ///< mean ~1/1000 of the static load
  kForcesThousandTooLarge,        ///< mean ~1000 times the static load
  kForcesTensile,                 ///< mean ~ minus the static load
  kForcesOffStaticLoad,           ///< mean otherwise far from the static load
  kIrregularityInMillimetres,     ///< rms ~1000 times measured track's
  kIrregularityInMicrometres,     ///< rms ~1e6 times measured track's
  kIrregularityThousandTooSmall,  ///< rms ~1/1000 of the smallest plausible
  kIrregularityOutOfRange,        ///< rms otherwise outside the range
  kSpeedMismatch,                 ///< the wheelbase notches imply another speed
};

/// The accepted ranges.
struct PlausibilityLimits {
  /// Mean record force over the static wheel load (all four wheels
  /// together), accepted range [-]: a wrong parameter set within a factor of
  /// a few is left to the fit's verdict.
  double force_ratio_min = 0.2;
  /// Upper end of that range [-].
  double force_ratio_max = 5.0;
  /// Smallest plausible standard deviation of a measured irregularity [m]
  /// (10 nm, far below rail roughness; a flat profile, rms 0, is accepted).
  double irregularity_rms_min = 1e-8;
  /// Largest plausible one [m]: poor track has a few mm of longitudinal
  /// level over 3-25 m (EN 13848-6 quality classes), 50 mm is beyond any.
  double irregularity_rms_max = 0.05;
  /// Compare the speed with the record's wheelbase notches (false: not;
  /// a fit with v free finds the speed itself).
  bool check_speed = true;
  /// Records shorter than this are not checked for speed [samples].
  std::size_t speed_min_samples = 4096;
  /// Notches are used up to this frequency (and 0.4 f_s) [Hz].
  double speed_max_hz = 300.0;
  /// Relative speed difference accepted [-].
  double speed_tolerance = 0.1;
  /// The notches must be this deep at the implied speed, in mean
  /// ln(P_D / P_S) contrast [-] (and half of it deeper than at the declared
  /// speed): a record without broadband content is not judged.
  double speed_min_contrast = 5.0;

  /// InputError at the field unless 0 < min < max, finite.
  void Validate() const;
};

/// One implausibility: what, the factor that would cure it, and the message.
struct PlausibilityFinding {
  PlausibilityProblem problem = PlausibilityProblem::kForcesOffStaticLoad;
  /// JSON pointer of the part ("/record/contact_force", "/irregularity").
  std::string where;
  /// The unit the values look to be in ("kN", "mm", "um"; "" none).
  std::string likely_unit;
  /// The sentence: measured value, reference, likely unit and the cure.
  std::string message;
};

/// The first implausibility of `dataset` (forces, then the irregularity),
/// nullopt when none. Missing force samples (NaN) are left out of the mean.
std::optional<PlausibilityFinding> FindImplausibility(
    const Dataset& dataset, const PlausibilityLimits& limits = {});

/// Throws the first finding as InputError(dataset.file, where, message).
void CheckPlausibility(const Dataset& dataset,
                       const PlausibilityLimits& limits = {});

}  // namespace railid

#endif  // RAILID_COUPLED_PLAUSIBILITY_H_
