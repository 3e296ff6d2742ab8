// SPDX-License-Identifier: MIT
// The loaders under fuzzing (fuzz_targets.h). Besides "no exception but
// InputError", two properties the headers promise are checked on every
// input that loads: a parameter set and a dataset written back by
// ParametersToJson / DatasetToJson load again to the same document.
#include "fuzz_targets.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <system_error>
#include <variant>

#include "railid/core/error.h"
#include "railid/fe/fe_support.h"
#include "railid/io/fe_support_json.h"
#include "railid/io/csv_import.h"
#include "railid/io/dataset_json.h"
#include "railid/io/irregularity_json.h"
#include "railid/io/json_input.h"
#include "railid/io/params_json.h"
#include "railid/io/study_json.h"
#include "railid/params/parameters.h"

#ifndef RAILID_SOURCE_DIR
#error \
    "RAILID_SOURCE_DIR must name the source tree (for study and irregularity inputs)"
#endif

namespace railid {
namespace fuzz {
namespace {

// Files that studies ("params") and irregularity specs ("profile_file") name
// are opened by the loaders; larger ones than this are not followed, so
// that the fuzzer measures the parser and not the disk.
constexpr std::uintmax_t kMaxFollowedFileBytes = 1 << 20;

std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A loader's "file" label inside datasets/<folder>/, so that relative names
// in the corpus inputs ("../params/manchester_ballasted.json") resolve to
// the bundled files.
std::string LabelIn(const char* folder) {
  return std::string(RAILID_SOURCE_DIR) + "/datasets/" + folder +
         "/fuzz_input.json";
}

// False when some string in `j`, read as a path relative to `base` (or
// absolute), names something other than a small regular file: /dev/zero, a
// FIFO or /dev/stdin would make the loader read forever or block, which is
// the operating system's behaviour and not a loader bug.
bool FollowsOnlySmallFiles(const nlohmann::json& j,
                           const std::filesystem::path& base) {
  if (j.is_string()) {
    const std::filesystem::path name(j.get_ref<const std::string&>());
    const std::filesystem::path path = name.is_relative() ? base / name : name;
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (error || !std::filesystem::exists(status)) return true;
    if (!std::filesystem::is_regular_file(status)) return false;
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    return !error && bytes <= kMaxFollowedFileBytes;
  }
  if (j.is_structured()) {
    for (const auto& element : j) {
      if (!FollowsOnlySmallFiles(element, base)) return false;
    }
  }
  return true;
}

// Parses `text` for the path screen above; true when it does not parse
// (the loader then reports the syntax error itself).
bool SafeToLoad(const std::string& text, const std::string& label) {
  nlohmann::json j;
  try {
    j = ParseJsonText(text, label);
  } catch (const InputError&) {
    return true;
  }
  return FollowsOnlySmallFiles(j, std::filesystem::path(label).parent_path());
}

[[noreturn]] void PropertyFailed(const std::string& what) {
  throw std::logic_error("fuzz property violated: " + what);
}

bool FuzzParams(const std::uint8_t* data, std::size_t size) {
  const std::string label = "params.json";
  try {
    const Parameters<double> p = ParametersFromText(Text(data, size), label);
    const std::string written = ParametersToJson(p).dump();
    const Parameters<double> again = ParametersFromText(written, label);
    if (ParametersToJson(again).dump() != written) {
      PropertyFailed("ParametersToJson does not load back to itself: " +
                     written);
    }
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool FuzzDataset(const std::uint8_t* data, std::size_t size) {
  const std::string label = "dataset.json";
  try {
    const Dataset d = DatasetFromText(Text(data, size), label);
    DescribeDatasetCapabilities(d);
    const std::string written = DatasetToJson(d).dump();
    const Dataset again = DatasetFromText(written, label);
    if (DatasetToJson(again).dump() != written) {
      PropertyFailed("DatasetToJson does not load back to itself");
    }
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool FuzzStudy(const std::uint8_t* data, std::size_t size) {
  const std::string label = LabelIn("studies");
  const std::string text = Text(data, size);
  if (!SafeToLoad(text, label)) return false;
  try {
    StudyFromText(text, label);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool FuzzIrregularity(const std::uint8_t* data, std::size_t size) {
  const std::string label = LabelIn("irregularity");
  const std::string text = Text(data, size);
  if (!SafeToLoad(text, label)) return false;
  try {
    IrregularityFromText(text, label);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool FuzzFeSupport(const std::uint8_t* data, std::size_t size) {
  try {
    const FeSupport support = FeSupportFromText(
        Text(data, size), "support.json", Parameters<double>{});
    support.RailStiffnessPerMetre();
    support.StaticStiffnessPerMetre();
  } catch (const InputError&) {
    return false;
  }
  return true;
}

// The three CSV readers on the same bytes: force records (identify import
// --forces), uniform profile grids (--irregularity) and measured profiles
// (an irregularity spec's profile_file).
bool FuzzCsv(const std::uint8_t* data, std::size_t size) {
  const std::string text = Text(data, size);
  bool accepted = false;
  try {
    ParseForceCsv(text, "forces.csv", 2048.0, 0.0);
    accepted = true;
  } catch (const InputError&) {
  }
  try {
    ParseProfileGridCsv(text, "profile.csv");
    accepted = true;
  } catch (const InputError&) {
  }
  try {
    ParseProfileCsv(text, "profile.csv");
    accepted = true;
  } catch (const InputError&) {
  }
  return accepted;
}

}  // namespace

const std::vector<FuzzTarget>& FuzzTargets() {
  static const std::vector<FuzzTarget> targets = {
      {"params", &FuzzParams},
      {"dataset", &FuzzDataset},
      {"study", &FuzzStudy},
      {"irregularity", &FuzzIrregularity},
      {"fe_support", &FuzzFeSupport},
      {"csv", &FuzzCsv},
  };
  return targets;
}

const FuzzTarget* FindFuzzTarget(const std::string& name) {
  for (const FuzzTarget& target : FuzzTargets()) {
    if (name == target.name) return &target;
  }
  return nullptr;
}

}  // namespace fuzz
}  // namespace railid
