// SPDX-License-Identifier: MIT
// Plausibility of a dataset before any work on it (`identify import`, `fit`,
// `profile`, `batch`; docs/import.md): is the record's level that of the
// parameter set's static wheel loads, and is the irregularity's size that of
// measured track? A factor near 1000 is named as the unit mistake it most
// likely is (kN for N, mm for m). Checked here because the static solution
// (eq. 18) is the lowest layer that knows the static wheel loads.
//
// Not checked: the speed against the record's spectrum (the wheelbase
// filter's notches at multiples of v / (L_i - L_j)); on the bundled records
// those notches are not deep enough to locate reliably, so no check is made
// rather than a flaky one (docs/import.md).
#ifndef RAILID_COUPLED_PLAUSIBILITY_H_
#define RAILID_COUPLED_PLAUSIBILITY_H_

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
