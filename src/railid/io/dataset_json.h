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

#include "railid/irregularity/irregularity.h"
#include "railid/params/parameters.h"

namespace railid {

inline constexpr const char* kDatasetFormat = "railid-dataset/1";

/// The measured (or synthesised) wheel-rail forces.
struct ForceRecord {
  double sample_rate = 0.0;  ///< [Hz], > 0
  double x0 = 0.0;  ///< carbody-centre position at the first sample [m]
  /// Total contact force of wheels 1..4 (wheel 1 leading), compression
  /// positive, equal lengths >= 2 [N].
  std::array<std::vector<double>, 4> contact_force;

  std::size_t size() const { return contact_force[0].size(); }
  /// Duration covered by the samples, (n - 1) / sample_rate [s].
  double duration() const;
};

/// The optional "fit" block: which parameters to free, their bounds and the
/// frequency band of the residual.
struct FitSettings {
  std::vector<std::string> free;  ///< paper names (ParameterTable)
  /// Per-parameter [lower, upper] in the parameter's SI unit, lower < upper.
  std::vector<std::pair<std::string, std::array<double, 2>>> bounds;
  std::optional<std::array<double, 2>> band_hz;  ///< [f_lo, f_hi], 0 <= lo < hi
};

/// The optional "generator" block of a synthetic dataset: what made it,
/// with every seed, so that anyone can make the same record again.
struct GeneratorInfo {
  std::string program;       ///< "identify simulate"
  std::string engine;        ///< "exact" or "fe"
  double noise_sigma = 0.0;  ///< standard deviation of the added noise [N]
  uint64_t noise_seed = 0;   ///< seed of the noise
  /// Seed of a generated irregularity (absent for a sampled profile).
  std::optional<uint64_t> irregularity_seed;
};

struct Dataset {
  std::string file;         ///< where it was loaded from ("" if built)
  std::string description;  ///< free text
  Parameters<double> params;
  ForceRecord record;
  std::optional<SampledProfile> irregularity;
  /// Known true values of parameters (synthetic data), by paper name.
  std::vector<std::pair<std::string, double>> truth;
  std::optional<FitSettings> fit;
  std::optional<GeneratorInfo> generator;
};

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
/// form (so rerunning a generator reproduces a file byte for byte).
nlohmann::ordered_json DatasetToJson(const Dataset& dataset);

/// Throws InputError (dataset.file, "/irregularity", ...) unless the
/// irregularity covers every wheel position x0 + v t + L_i for t in
/// [-lead_in, duration + lead_out] [s], naming the shortfall in metres at
/// either end (record synthesis reads a short lead-out past the record:
/// SynthesisLeadOut in response/record.h). Throws too when there is no
/// irregularity, saying that `purpose` ("record synthesis", "the
/// frequency-response fit") needs one.
void RequireIrregularityCoverage(const Dataset& dataset,
                                 double lead_in,
                                 const std::string& purpose,
                                 double lead_out = 0.0);

/// One line for people about what the dataset allows: "" when it is
/// complete, otherwise what is missing and what can still be done ("no
/// irregularity: the record can be plotted ..."). For the CLI's stderr.
std::string DescribeDatasetCapabilities(const Dataset& dataset);

// Note: JSON objects do not keep their key order through the parser, so
// DatasetFromJson returns `truth` and `fit->bounds` in the paper's order of
// the parameters (ParameterTable) and DatasetToJson writes them in that
// order; `fit->free` keeps the order of the file.

}  // namespace railid

#endif  // RAILID_IO_DATASET_JSON_H_
