// SPDX-License-Identifier: MIT
#include "railid/workflows/batch.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/workflows/fit_input.h"
#include "railid/io/fit_json.h"
#include "railid/io/atomic_file.h"

namespace railid {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSummaryFile = "batch.json";

std::string Trim(const std::string& s) {
  const std::size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const std::size_t end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::string LineWhere(int line) { return "line " + std::to_string(line); }


}  // namespace

BatchPlan PlanBatch(const std::string& list_file,
                    const std::string& out_dir,
                    const std::vector<std::string>& start) {
  BatchPlan plan;
  plan.list_file = list_file;
  plan.out_dir = out_dir;
  plan.start = start;
  std::ifstream in(list_file);
  if (!in) {
    throw InputError(
        list_file,
        "",
        std::string("cannot read the dataset list: ") + std::strerror(errno));
  }
  const fs::path folder = fs::path(list_file).parent_path();
  std::map<std::string, int> stem_lines;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::string listed = Trim(text);
    if (listed.empty() || listed[0] == '#') continue;
    BatchEntry entry;
    entry.line = line;
    entry.dataset = (folder / listed).lexically_normal().string();
    const std::string stem = fs::path(listed).stem().string();
    entry.output = stem + ".fit.json";
    const auto [previous, inserted] = stem_lines.emplace(stem, line);
    if (!inserted) {
      throw InputError(list_file,
                       LineWhere(line),
                       "dataset \"" + listed + "\" has the file stem \"" +
                           stem + "\" of the dataset on line " +
                           std::to_string(previous->second) +
                           ": both would write " + entry.output +
                           " (expected distinct file names)");
    }
    std::error_code error;
    if (!fs::is_regular_file(entry.dataset, error)) {
      throw InputError(list_file,
                       LineWhere(line),
                       "dataset \"" + listed + "\" (" + entry.dataset +
                           ") is not a readable file: expected the path of a "
                           "railid-dataset/1 file, relative to the list's "
                           "folder or absolute");
    }
    try {
      LoadFitDataset(entry.dataset, start);
    } catch (const InputError& e) {
      throw InputError(e.file(),
                       e.where(),
                       e.detail() + " (dataset on line " +
                           std::to_string(line) + " of " + list_file + ")");
    }
    plan.entries.push_back(entry);
  }
  if (in.bad()) {
    throw InputError(list_file, "", "read error in the dataset list");
  }
  if (plan.entries.empty()) {
    throw InputError(list_file,
                     "",
                     "no datasets: expected one dataset path per line "
                     "(blank lines and '#' comment lines are skipped)");
  }
  std::error_code error;
  if (fs::exists(out_dir, error) && !fs::is_directory(out_dir, error)) {
    throw InputError(
        "",
        "out_dir",
        out_dir + " exists and is not a folder: expected a folder");
  }
  std::vector<std::string> inputs = {list_file};
  for (const BatchEntry& e : plan.entries) inputs.push_back(e.dataset);
  for (const BatchEntry& e : plan.entries)
    CheckOutputIsNotAnInput(BatchOutputPath(plan, e.output), inputs, "out_dir");
  CheckOutputIsNotAnInput(BatchOutputPath(plan, kSummaryFile), inputs, "out_dir");
  return plan;
}

std::string FitBatchEntry(const BatchPlan& plan,
                          int k,
                          const FitOptions& options) {
  RAILID_CHECK(k >= 0 && k < static_cast<int>(plan.entries.size()),
               "entry " << k);
  const Dataset dataset = LoadFitDataset(plan.entries[k].dataset, plan.start);
  const FitSummary summary = Fit(dataset, options);
  return FitSummaryToJson(summary, dataset).dump(2) + "\n";
}

void WriteBatch(const BatchPlan& plan,
                const std::vector<std::string>& fits,
                const nlohmann::ordered_json& summary) {
  RAILID_CHECK(
      fits.size() == plan.entries.size(),
      fits.size() << " results for " << plan.entries.size() << " datasets");
  std::error_code error;
  fs::create_directories(plan.out_dir, error);
  if (error) {
    throw InputError(
        "",
        "out_dir",
        "cannot create the folder " + plan.out_dir + ": " + error.message());
  }
  for (std::size_t k = 0; k < fits.size(); ++k)
    WriteFileAtomically(BatchOutputPath(plan, plan.entries[k].output), fits[k]);
  // Last, so that its presence says the batch is complete.
  WriteFileAtomically(BatchOutputPath(plan, kSummaryFile), summary.dump(2) + "\n");
}

}  // namespace railid
