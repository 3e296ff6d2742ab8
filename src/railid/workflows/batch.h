// SPDX-License-Identifier: MIT
// `identify batch` as library calls: a list of datasets (one path per line)
// is planned and validated in full before any fit, each dataset is fitted as
// `identify fit` fits it (one task of a task map: threads or MPI ranks, see
// task_map.h), and the fit documents plus a railid-batch/1 summary are
// written to one folder (docs/distributed.md, docs/formats.md).
#ifndef RAILID_WORKFLOWS_BATCH_H_
#define RAILID_WORKFLOWS_BATCH_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "railid/data/batch_plan.h"
#include "railid/identification/fit.h"
#include "railid/io/batch_json.h"

namespace railid {

/// Reads `list_file` (one dataset path per line; blank lines and lines
/// whose first non-blank character is '#' are skipped; surrounding blanks
/// are trimmed) and validates everything before any fit: each dataset loads
/// (LoadFitDataset with `start`), no two have the same file stem, and no
/// output (out_dir/<stem>.fit.json, out_dir/batch.json) is an input.
/// InputError naming the list file and line, or the dataset file and JSON
/// path (with the list line appended); one about `out_dir` has where()
/// "out_dir" (with the output file as file() when it would overwrite an
/// input), one about `start` where() "start".
BatchPlan PlanBatch(const std::string& list_file,
                    const std::string& out_dir,
                    const std::vector<std::string>& start);

/// Fits entry k of the plan: the railid-fit/1 document, byte for byte what
/// `identify fit DATASET --start ... --out` writes with the same options.
/// A fit that does not converge is a result (its termination says so).
std::string FitBatchEntry(const BatchPlan& plan,
                          int k,
                          const FitOptions& options);

/// Creates out_dir and writes each fit document to out_dir/<stem>.fit.json,
/// then `summary` to out_dir/batch.json, all atomically (InputError with
/// where() "out_dir" when the folder cannot be created).
void WriteBatch(const BatchPlan& plan,
                const std::vector<std::string>& fits,
                const nlohmann::ordered_json& summary);

}  // namespace railid

#endif  // RAILID_WORKFLOWS_BATCH_H_
