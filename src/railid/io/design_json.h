// SPDX-License-Identifier: MIT
// Result documents of `identify tune` (railid-tune/1) and `identify sweep`
// (railid-sweep/1), docs/study-format.md.
#ifndef RAILID_IO_DESIGN_JSON_H_
#define RAILID_IO_DESIGN_JSON_H_

#include <nlohmann/json.hpp>

#include "railid/design/study.h"
#include "railid/design/sweep.h"
#include "railid/design/tune.h"

namespace railid {

/// Optimum variables and params, objective and constraints before and
/// after, modes before and after, evaluation history, termination.
nlohmann::ordered_json TuneSummaryToJson(const Study& study,
                                         const TuneSummary& summary);

/// Axes, and per grid point (row-major, last axis fastest) every quantity,
/// the objective, the violations and feasibility.
nlohmann::ordered_json SweepSummaryToJson(const Study& study,
                                          const SweepSummary& summary);

/// A quantity's value for output: +inf critical speed as "none in range",
/// NaN as null.
nlohmann::ordered_json QuantityValueToJson(const QuantityValue& q);

}  // namespace railid

#endif  // RAILID_IO_DESIGN_JSON_H_
