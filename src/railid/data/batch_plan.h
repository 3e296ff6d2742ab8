// SPDX-License-Identifier: MIT
// The plan of `identify batch` (workflows/batch.h): the datasets of a list
// and where their fits go, validated before any fit. Its own header, below
// io/, so that the railid-batch/1 writer (io/batch_json.h) and the
// orchestration share it.
#ifndef RAILID_DATA_BATCH_PLAN_H_
#define RAILID_DATA_BATCH_PLAN_H_

#include <string>
#include <vector>

namespace railid {

/// One dataset of the list.
struct BatchEntry {
  /// The listed path; relative ones joined to the list's folder, so that it
  /// names the file from the working directory (as `identify fit` is given).
  std::string dataset;
  int line = 0;        ///< 1-based line of the list file
  std::string output;  ///< file name in the output folder: <stem>.fit.json
};

struct BatchPlan {
  std::string list_file;            ///< the dataset list
  std::string out_dir;              ///< the output folder
  std::vector<std::string> start;   ///< NAME=VALUE overrides of every dataset
  std::vector<BatchEntry> entries;  ///< in list order
};

/// How one dataset's fit ended, from Ceres' termination.
enum class BatchStatus {
  kConverged,     ///< CONVERGENCE
  kNotConverged,  ///< NO_CONVERGENCE: the iteration limit
  kFailed,        ///< any other
};

/// "converged", "not converged", "failed" (as railid-batch/1 records it).
inline const char* ToString(BatchStatus status) {
  switch (status) {
    case BatchStatus::kConverged:
      return "converged";
    case BatchStatus::kNotConverged:
      return "not converged";
    case BatchStatus::kFailed:
      return "failed";
  }
  return "?";
}

}  // namespace railid

#endif  // RAILID_DATA_BATCH_PLAN_H_
