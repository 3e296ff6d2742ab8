// SPDX-License-Identifier: MIT
// A small campaign for the `identify batch` tests: three short synthetic
// records with 1 % noise (different noise seeds) in a folder with a dataset
// list, the fit options of a quick local fit, and comparison of result
// folders up to the wall-clock times (the only thing allowed to differ).
#ifndef RAILID_TESTING_BATCH_FIXTURES_H_
#define RAILID_TESTING_BATCH_FIXTURES_H_

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "railid/io/dataset_json.h"
#include "testing/synthetic_dataset.h"
#include "testing/test_util.h"

namespace railid {
namespace testing {

// Record length of each dataset [s]: short enough for a fit well under a
// second, long enough (3 000 samples) for four parameters.
constexpr double kBatchRecordSeconds = 1.5;
constexpr double kBatchNoise = 0.01;  // relative noise of the records
constexpr uint64_t kBatchSeeds[] = {11, 12, 13};

/// Writes data/a.json, data/b.json, data/c.json and data/list.txt (relative
/// paths, a comment and a blank line) into `dir`; returns the list's path.
inline std::string WriteBatchCampaign(const TempDir& dir) {
  // Simulated once per test program: the synthesis takes longer than a fit.
  static const std::vector<std::string> texts = [] {
    std::vector<std::string> out;
    for (uint64_t seed : kBatchSeeds) {
      out.push_back(DatasetToJson(SyntheticDataset(
                                      kBatchRecordSeconds, kBatchNoise, seed))
                        .dump() +
                    "\n");
    }
    return out;
  }();
  std::filesystem::create_directories(dir.Path("data"));
  const char* names[] = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i)
    dir.File(std::string("data/") + names[i] + ".json", texts[i]);
  return dir.File(
      "data/list.txt",
      "# campaign of the batch tests\na.json\n\n  b.json  \nc.json\n");
}

/// The datasets of WriteBatchCampaign as the batch names them.
inline std::vector<std::string> BatchCampaignDatasets(const TempDir& dir) {
  return {dir.Path("data/a.json"),
          dir.Path("data/b.json"),
          dir.Path("data/c.json")};
}

/// A quick local fit of s and k from 10 % off the truth.
inline std::vector<std::string> BatchFitOptions() {
  return {
      "--method", "local", "--free", "s,k", "--start", "s=1.034e8,k=4.77e4"};
}

/// Expects folders `a` and `b` to hold the same files with the same bytes;
/// returns the number of files compared.
inline int ExpectSameResults(const std::string& a, const std::string& b) {
  std::set<std::string> names_a, names_b;
  for (const auto& e : std::filesystem::directory_iterator(a))
    names_a.insert(e.path().filename().string());
  for (const auto& e : std::filesystem::directory_iterator(b))
    names_b.insert(e.path().filename().string());
  EXPECT_EQ(names_a, names_b);
  int compared = 0;
  for (const std::string& name : names_a) {
    if (!names_b.count(name)) continue;
    const std::string text_a = ReadFile(a + "/" + name);
    EXPECT_FALSE(text_a.empty()) << name;
    EXPECT_EQ(text_a, ReadFile(b + "/" + name)) << name;
    ++compared;
  }
  return compared;
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTING_BATCH_FIXTURES_H_
