// SPDX-License-Identifier: MIT
// `identify batch` as library calls: a list of datasets (one path per line)
// is planned and validated in full before any fit, each dataset is fitted as
// `identify fit` fits it (one task of a task map: threads or MPI ranks, see
// task_map.h), and the fit documents plus a railid-batch/1 summary are
// written to one folder (docs/distributed.md, docs/formats.md).
#ifndef RAILID_WORKFLOWS_BATCH_H_
#define RAILID_WORKFLOWS_BATCH_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "railid/identification/fit.h"

namespace railid {

inline constexpr const char* kBatchFormat = "railid-batch/1";

/// One dataset of the list.
struct BatchEntry {
  /// The listed path; relative ones joined to the list's folder, so that it
  /// names the file from the working directory (as `identify fit` is given).
  std::string dataset;
  int line = 0;        ///< 1-based line of the list file
  std::string output;  ///< file name in the output folder: <stem>.fit.json
};

struct BatchPlan {
  std::string list_file;
  std::string out_dir;
  std::vector<std::string> start;   ///< --start overrides of every dataset
  std::vector<BatchEntry> entries;  ///< in list order
};

/// Reads `list_file` (one dataset path per line; blank lines and lines
/// whose first non-blank character is '#' are skipped; surrounding blanks
/// are trimmed) and validates everything before any fit: each dataset loads
/// (LoadFitDataset with `start`), no two have the same file stem, and no
/// output (out_dir/<stem>.fit.json, out_dir/batch.json) is an input.
/// InputError naming the list file and line, or the dataset file and JSON
/// path (with the list line appended).
BatchPlan PlanBatch(const std::string& list_file,
                    const std::string& out_dir,
                    const std::vector<std::string>& start);

/// The plan as JSON text and back (to hand it from MPI rank 0 to the others).
std::string BatchPlanToJson(const BatchPlan& plan);
BatchPlan BatchPlanFromJson(const std::string& text);

/// Fits entry k of the plan: the railid-fit/1 document, byte for byte what
/// `identify fit DATASET --start ... --out` writes with the same options.
/// A fit that does not converge is a result (its termination says so).
std::string FitBatchEntry(const BatchPlan& plan,
                          int k,
                          const FitOptions& options);

/// "converged" (Ceres' CONVERGENCE), "not converged" (NO_CONVERGENCE: the
/// iteration limit) or "failed" (any other), from FitSummary::termination.
std::string FitStatus(const std::string& termination);

/// The railid-batch/1 summary of the fit documents (in plan order): per
/// dataset its path, list line, output file, status ("converged", "not
/// converged" or "failed", from Ceres' termination), termination, method,
/// model-check verdict, time and seed.
nlohmann::ordered_json BatchSummaryToJson(const BatchPlan& plan,
                                          const std::vector<std::string>& fits,
                                          uint64_t seed);

/// Creates out_dir and writes each fit document to out_dir/<stem>.fit.json,
/// then `summary` to out_dir/batch.json, all atomically.
void WriteBatch(const BatchPlan& plan,
                const std::vector<std::string>& fits,
                const nlohmann::ordered_json& summary);

}  // namespace railid

#endif  // RAILID_WORKFLOWS_BATCH_H_
