// SPDX-License-Identifier: MIT
// The documents of `identify batch` (docs/distributed.md, docs/formats.md):
// the plan as JSON text (rank 0 hands it to the other MPI ranks) and the
// railid-batch/1 summary of the fit documents.
#ifndef RAILID_IO_BATCH_JSON_H_
#define RAILID_IO_BATCH_JSON_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "railid/data/batch_plan.h"

namespace railid {

inline constexpr const char* kBatchFormat = "railid-batch/1";

/// out_dir/name: where a file of the batch is written.
std::string BatchOutputPath(const BatchPlan& plan, const std::string& name);

/// The plan as JSON text and back.
std::string BatchPlanToJson(const BatchPlan& plan);
BatchPlan BatchPlanFromJson(const std::string& text);

/// The status of a fit from the termination its railid-fit/1 document
/// records ("CONVERGENCE: ...", FitTermination::ToString).
BatchStatus BatchStatusOfTermination(const std::string& termination);

/// The railid-batch/1 summary of the fit documents (in plan order): per
/// dataset its path, list line, output file, status, termination, method,
/// model-check verdict and seed; and the count of converged fits.
nlohmann::ordered_json BatchSummaryToJson(const BatchPlan& plan,
                                          const std::vector<std::string>& fits,
                                          uint64_t seed);

}  // namespace railid

#endif  // RAILID_IO_BATCH_JSON_H_
