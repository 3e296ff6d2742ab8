// SPDX-License-Identifier: MIT
// The irregularity input of `identify simulate` (docs/dataset-format.md):
// either a sampled profile, the dataset's `irregularity` block
//   {"x_start": -200.0, "dx": 0.005, "values": [...]}            (metres)
// or a generator specification
//   {"components": [{"spectrum": "german_low", "wavelength_m": [0.5, 80]},
//                   {"spectrum": "rail_roughness"},
//                   {"harmonic": {"amplitude_m": 1e-3, "wavelength_m": 2}},
//                   {"dip": {"x_m": 40, "depth_m": 2e-3, "length_m": 1}},
//                   {"joints": {"x_first_m": 0, "spacing_m": 25,
//                               "depth_m": 1e-3, "length_m": 0.5}},
//                   {"profile_file": "measured.csv"}],
//    "seed": 1}
// validated like parameter files (strict keys, paths, units in messages).
#ifndef RAILID_IO_IRREGULARITY_JSON_H_
#define RAILID_IO_IRREGULARITY_JSON_H_

#include <nlohmann/json.hpp>
#include <string>

#include "railid/irregularity/irregularity.h"

namespace railid {

/// Reads and validates an irregularity file (either form). Profile files of
/// "profile_file" components are resolved relative to the folder of `path`.
IrregularityInput LoadIrregularityFile(const std::string& path);

/// Parses and validates the text of an irregularity file
/// (LoadIrregularityFile is this on the file's bytes); `file` labels errors
/// and anchors relative profile_file paths.
IrregularityInput IrregularityFromText(const std::string& text,
                                       const std::string& file);

/// Validates a parsed document; `file` labels errors and anchors relative
/// profile_file paths.
IrregularityInput IrregularityFromJson(const nlohmann::json& j,
                                       const std::string& file);

/// A sampled-profile block {"x_start", "dx", "values"} at `pointer` of
/// `file` (also used by the dataset loader). Requires dx > 0, >= 2 finite
/// values.
SampledProfile SampledProfileFromJson(const nlohmann::json& j,
                                      const std::string& file,
                                      const std::string& pointer);

/// The block form of a sampled profile (numbers in shortest round-trip form).
nlohmann::ordered_json SampledProfileToJson(const SampledProfile& profile);

/// Reads a measured profile: CSV with two columns x [m], r [m], an optional
/// header line, '#' comments; x strictly increasing. Errors name the file,
/// the line and the column.
ProfileComponent LoadProfileCsv(const std::string& path);

/// LoadProfileCsv of the CSV `text`; `file` labels errors.
ProfileComponent ParseProfileCsv(const std::string& text,
                                 const std::string& file);

}  // namespace railid

#endif  // RAILID_IO_IRREGULARITY_JSON_H_
