// SPDX-License-Identifier: MIT
// Runs every seed (fuzz/corpus/<target>/) and every reproducer of a past
// finding (fuzz/regressions/<target>/) through the fuzz targets' entry
// functions, compiled here as ordinary code without libFuzzer: each input
// must load or be rejected with railid::InputError, nothing else
// (docs/hardening.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_targets.h"
#include "railid/core/error.h"

namespace railid {
namespace fuzz {
namespace fuzz_corpus_test {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(RAILID_SOURCE_DIR) / "fuzz";

std::vector<fs::path> FilesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)),
                     std::istreambuf_iterator<char>());
}

// Runs one input and returns whether it loaded; a failure names the file
// and the exception.
bool ExpectOnlyInputError(const FuzzTarget& target, const fs::path& file) {
  SCOPED_TRACE(file.string());
  const std::string bytes = ReadBytes(file);
  try {
    return target.run(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                      bytes.size());
  } catch (const std::exception& e) {
    ADD_FAILURE() << target.name << ": " << file << " escaped with "
                  << e.what();
  } catch (...) {
    ADD_FAILURE() << target.name << ": " << file
                  << " escaped with a non-std exception";
  }
  return false;
}

TEST(FuzzCorpusTest, EveryCorpusFolderNamesATarget) {
  for (const char* kind : {"corpus", "regressions"}) {
    if (!fs::is_directory(kFuzzDir / kind)) continue;
    for (const auto& entry : fs::directory_iterator(kFuzzDir / kind)) {
      EXPECT_NE(FindFuzzTarget(entry.path().filename().string()), nullptr)
          << entry.path() << " is not a fuzz target's folder";
    }
  }
}

TEST(FuzzCorpusTest, EveryTargetHasSeeds) {
  for (const FuzzTarget& target : FuzzTargets()) {
    EXPECT_FALSE(FilesIn(kFuzzDir / "corpus" / target.name).empty())
        << "no seeds in fuzz/corpus/" << target.name;
  }
}

// The seeds are valid files (fuzz/make_corpus.py keeps the cut datasets
// loadable), so that the fuzzer starts from inputs that reach every check.
TEST(FuzzCorpusTest, EverySeedLoads) {
  for (const FuzzTarget& target : FuzzTargets()) {
    for (const fs::path& file : FilesIn(kFuzzDir / "corpus" / target.name)) {
      EXPECT_TRUE(ExpectOnlyInputError(target, file))
          << target.name << ": the seed " << file << " does not load";
    }
  }
}

TEST(FuzzCorpusTest, SeedsAndRegressionsGiveOnlyInputErrors) {
  int inputs = 0;
  for (const FuzzTarget& target : FuzzTargets()) {
    for (const char* kind : {"corpus", "regressions"}) {
      for (const fs::path& file : FilesIn(kFuzzDir / kind / target.name)) {
        ExpectOnlyInputError(target, file);
        ++inputs;
      }
    }
  }
  EXPECT_GT(inputs, 0);
}

}  // namespace fuzz_corpus_test
}  // namespace fuzz
}  // namespace railid
