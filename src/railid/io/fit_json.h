// SPDX-License-Identifier: MIT
// The result of `identify fit` (format railid-fit/1, docs/formats.md): the
// estimates with standard errors, 95 % intervals, correlations and
// identifiability, the optimiser's account, the fit quality and the full
// parameter set with the estimates substituted (usable by every command).
#ifndef RAILID_IO_FIT_JSON_H_
#define RAILID_IO_FIT_JSON_H_

#include <nlohmann/json.hpp>

#include "railid/identification/fit.h"

namespace railid {

nlohmann::ordered_json FitSummaryToJson(const FitSummary& summary,
                                        const Dataset& dataset);

inline constexpr const char* kFitModelFormat = "railid-fit-model/1";

/// The modelled contact forces at the estimate, format railid-fit-model/1
/// (what tools/plot_fit.py draws beside the record): the record's sample
/// rate and the four wheels' full-band forces [N].
nlohmann::ordered_json FitModelToJson(const FitSummary& summary,
                                      const Dataset& dataset);

}  // namespace railid

#endif  // RAILID_IO_FIT_JSON_H_
