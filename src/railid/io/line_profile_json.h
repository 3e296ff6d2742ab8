// SPDX-License-Identifier: MIT
// The result of `identify profile`, format "railid-line-profile/1"
// (docs/profiles.md, docs/formats.md): the options, the window convention,
// one entry per window (estimates, standard errors, 95 % intervals,
// identifiability, fit quality, fallback, or the reason it is bad) and a
// summary. Deterministic: nothing in it depends on the thread count or on
// timing (timings go to stderr), so -j 1 and -j N give the same bytes.
#ifndef RAILID_IO_LINE_PROFILE_JSON_H_
#define RAILID_IO_LINE_PROFILE_JSON_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "railid/io/dataset_json.h"
#include "railid/identification/line_profile.h"

namespace railid {

inline constexpr const char* kLineProfileFormat = "railid-line-profile/1";

/// One window as JSON (also what a chain's results serialise to).
nlohmann::ordered_json WindowResultToJson(const WindowResult& window);

nlohmann::ordered_json LineProfileToJson(const LineProfileSummary& summary,
                                         const LineProfileOptions& options,
                                         const Dataset& dataset);

/// Chain `chain_index` of `plan` fitted (FitChain) and serialised: a JSON
/// array of its windows. The task `identify profile --mpi` hands out.
std::string FitChainToJsonText(const Dataset& dataset,
                               const ProfilePlan& plan,
                               int chain_index,
                               const LineProfileOptions& options);

/// The same document as LineProfileToJson, from the chains' texts in chain
/// order (FitChainToJsonText of each): what rank 0 writes after MpiMap.
nlohmann::ordered_json LineProfileFromChainTexts(
    const ProfilePlan& plan,
    const LineProfileOptions& options,
    const Dataset& dataset,
    const std::vector<std::string>& chains);

}  // namespace railid

#endif  // RAILID_IO_LINE_PROFILE_JSON_H_
