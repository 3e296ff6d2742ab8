// SPDX-License-Identifier: MIT
// The design quantities, one row each, like the parameter table
// (params/parameters.h ParameterTable()): the name a study file uses, the
// unit, what it measures, which evaluation computes it, how its per-speed
// values are aggregated and which study options it reads. The study loader
// (io/study_json.cc), the names in messages and results and the evaluation
// (quantities.cc) all read this table; adding a quantity is one row here,
// its QuantityKind and its evaluation function (docs/design.md, "Adding a
// quantity"). Data only: the loaders link it without the evaluation chain.
#ifndef RAILID_DESIGN_QUANTITY_TABLE_H_
#define RAILID_DESIGN_QUANTITY_TABLE_H_

#include <string>
#include <vector>

#include "railid/design/study.h"

namespace railid {

/// Which computation a quantity's value comes from.
enum class QuantityEvaluation {
  kSpectrum,        ///< the certified spectrum at each speed (spectrum.h)
  kForcedResponse,  ///< PSD integrals of the exact FRF at each speed
  kStatics,         ///< the static solution, once (speed-independent)
  kSpeedScan,       ///< a scan over a speed range, once (stability.h)
};

/// How the values at several speeds make the quantity's value.
enum class QuantityAggregate {
  kMin,    ///< the least (damping ratios)
  kMax,    ///< the largest (forces, accelerations)
  kFirst,  ///< the first speed's (modal frequencies, speed-independent)
};

/// A study option a quantity may carry besides its name (the keys of
/// docs/study-format.md, "Quantities and their options").
enum class QuantityOption {
  kBand,          ///< "band_hz" [f_lo, f_hi]
  kSpeed,         ///< "speed": one speed instead of the study's
  kSpeedRange,    ///< "speed_range" [v_min, v_max] (required)
  kSteps,         ///< "steps" of the speed scan
  kIrregularity,  ///< "irregularity" {spectrum, wavelength_m, scale} (required)
  kPoints,        ///< "points" of the PSD quadrature
  kPosition,      ///< "position" of the carbody acceleration
  kWeighting,     ///< "weighting": "none" or "Wb"
  kStage,         ///< "stage" of the static deflection
};

struct QuantityInfo {
  const char* name;       ///< as in the study file ("wheel_force_rms")
  QuantityKind kind;      ///< what is computed
  const char* mode_name;  ///< kModalFrequency: the mode, else ""
  const char* unit;       ///< SI unit of the value ("-" for ratios)
  const char* description;
  QuantityEvaluation evaluation;
  QuantityAggregate aggregate;
  /// The options the study may give, in the order messages list them.
  std::vector<QuantityOption> options;
};

/// Every quantity, in the order "expected one of ..." lists them.
const std::vector<QuantityInfo>& QuantityTable();

/// The row called `name`, or nullptr.
const QuantityInfo* FindQuantity(const std::string& name);

/// The row of spec.kind (for kModalFrequency the row of spec.mode_name when
/// there is one, else the first modal row: they share everything but the
/// name).
const QuantityInfo& QuantityInfoOf(const QuantitySpec& spec);

/// Whether the quantity is evaluated at each speed (else once).
bool SpeedDependent(QuantityEvaluation evaluation);

}  // namespace railid

#endif  // RAILID_DESIGN_QUANTITY_TABLE_H_
