// SPDX-License-Identifier: MIT
// The evaluation function of each QuantityKind (quantity_table.h): one value
// of one quantity of the candidate `p` at speed p.v (or once, for the
// speed-independent evaluations). Internal to design/: EvaluateQuantity
// (quantities.h) loops the speeds, names the speed in messages and
// aggregates.
#ifndef RAILID_DESIGN_QUANTITY_FUNCTIONS_H_
#define RAILID_DESIGN_QUANTITY_FUNCTIONS_H_

#include <string>

#include "railid/design/quantities.h"

namespace railid {

/// What one evaluation reads: the quantity, the candidate (at the speed
/// p.v for the speed-dependent ones) and the shared spectra (or nullptr).
struct QuantityAt {
  const QuantitySpec& spec;
  const Parameters<double>& p;
  const SpectrumSet* spectra;
};

/// Sets *value, or returns false with *why set (*value may then hold the
/// unusable value).
using QuantityFunction = bool (*)(const QuantityAt& at,
                                  double* value,
                                  std::string* why);

/// The function of `kind` (RAILID_CHECK that there is one).
QuantityFunction EvaluationFunction(QuantityKind kind);

// quantities.cc
bool MinDampingRatioAt(const QuantityAt& at, double* value, std::string* why);
bool ModalFrequencyAt(const QuantityAt& at, double* value, std::string* why);
bool CriticalSpeedOf(const QuantityAt& at, double* value, std::string* why);
bool StaticSuspensionDeflectionOf(const QuantityAt& at,
                                  double* value,
                                  std::string* why);

// forced_quantities.cc
/// wheel_force_rms and wheel_force_max_rms.
bool WheelForceRmsAt(const QuantityAt& at, double* value, std::string* why);
bool CarbodyAccelerationRmsAt(const QuantityAt& at,
                              double* value,
                              std::string* why);

}  // namespace railid

#endif  // RAILID_DESIGN_QUANTITY_FUNCTIONS_H_
