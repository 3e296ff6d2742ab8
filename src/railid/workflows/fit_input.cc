// SPDX-License-Identifier: MIT
#include "railid/workflows/fit_input.h"

#include "railid/core/error.h"
#include "railid/io/params_json.h"

namespace railid {

Dataset LoadFitDataset(const std::string& path,
                       const std::vector<std::string>& start) {
  Dataset dataset = LoadDatasetFile(path);
  RequireWinklerFoundation(dataset.params.track, "fit", path, "/params");
  dataset.params = ApplyParameterOverrides(dataset.params, start, "start");
  if (!dataset.irregularity) {
    throw InputError(
        path, "/irregularity", DescribeDatasetCapabilities(dataset));
  }
  return dataset;
}

}  // namespace railid
