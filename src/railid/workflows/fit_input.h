// SPDX-License-Identifier: MIT
// The dataset a fit starts from, as `identify fit` and `identify batch` read
// it: the validated file, the start overrides applied to its parameters,
// and an irregularity (the record residual needs one).
#ifndef RAILID_WORKFLOWS_FIT_INPUT_H_
#define RAILID_WORKFLOWS_FIT_INPUT_H_

#include <string>
#include <vector>

#include "railid/io/dataset_json.h"

namespace railid {

/// LoadDatasetFile(path), then ApplyParameterOverrides(params, start,
/// "start") (a bad override is an InputError at the field "start"); InputError (path, "/irregularity", what the dataset still
/// allows) when it has no irregularity.
Dataset LoadFitDataset(const std::string& path,
                       const std::vector<std::string>& start);

}  // namespace railid

#endif  // RAILID_WORKFLOWS_FIT_INPUT_H_
