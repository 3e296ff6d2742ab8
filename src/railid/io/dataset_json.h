// SPDX-License-Identifier: MIT
// Dataset files, format "railid-dataset/1" (docs/dataset-format.md):
//   {"format": "railid-dataset/1", "description": "...",
//    "params": {...43 parameters...},
//    "record": {"sample_rate": 2048.0, "x0": 0.0,
//               "contact_force": [[...], [...], [...], [...]]},
//    "irregularity": {"x_start": -200.0, "dx": 0.005, "values": [...]},
//    "truth": {"s": 9.4e7, ...},
//    "fit": {"free": ["s", "k", "sH", "kH"], "bounds": {"s": [1e7, 1e9]},
//            "band_hz": [2, 1200]}}
// Validated on load like parameter files. "irregularity", "truth", "fit"
// and "description" are optional.
#ifndef RAILID_IO_DATASET_JSON_H_
#define RAILID_IO_DATASET_JSON_H_

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railid/data/dataset.h"

namespace railid {

inline constexpr const char* kDatasetFormat = "railid-dataset/1";

/// How strictly the record is read.
struct DatasetLoadOptions {
  /// Accept null force samples (missing data) and load them as NaN. Only
  /// `identify profile` sets it: it marks the windows holding them as bad
  /// data; every other reader rejects them (docs/dataset-format.md).
  bool allow_missing_samples = false;
};

/// Reads and validates a dataset file. Besides structure, units and signs:
/// equal channel lengths, finite forces, names in truth/fit that are paper
/// parameters (with "did you mean"), bounds containing nothing invalid for
/// the parameter's sign constraint, and an irregularity that covers every
/// wheel position over the record (RequireIrregularityCoverage with no
/// lead-in).
Dataset LoadDatasetFile(const std::string& path,
                        const DatasetLoadOptions& options = {});

/// Parses and validates the text of a dataset file (LoadDatasetFile is this
/// on the file's bytes); `file` labels errors.
Dataset DatasetFromText(const std::string& text,
                        const std::string& file,
                        const DatasetLoadOptions& options = {});

/// Validates a parsed dataset; `file` labels errors.
Dataset DatasetFromJson(const nlohmann::json& j,
                        const std::string& file,
                        const DatasetLoadOptions& options = {});

/// The file form, keys in the order above; numbers in shortest round-trip
/// form (so rerunning a generator reproduces a file byte for byte); a NaN
/// force sample (missing, as `identify import` keeps gaps) is written null.
nlohmann::ordered_json DatasetToJson(const Dataset& dataset);

// Note: JSON objects do not keep their key order through the parser, so
// DatasetFromJson returns `truth` and `fit->bounds` in the paper's order of
// the parameters (ParameterTable) and DatasetToJson writes them in that
// order; `fit->free` keeps the order of the file.

}  // namespace railid

#endif  // RAILID_IO_DATASET_JSON_H_
