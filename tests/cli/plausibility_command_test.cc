// SPDX-License-Identifier: MIT
// The plausibility checks of `fit`, `profile` and `batch` through the real
// binary: a record in kN and a profile in mm (a short synthetic dataset with
// its forces divided, its profile multiplied by 1000) exit 2 before any work
// naming the unit; a speed the record's wheelbase notches contradict exits
// 2; --no-check fits anyway and the result records it.
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "railid/io/dataset_json.h"
#include "testing/batch_fixtures.h"
#include "testing/cli_runner.h"
#include "testing/synthetic_dataset.h"
#include "testing/test_util.h"

namespace railid {
namespace plausibility_command_test {

using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::testing::HasSubstr;

const Dataset& Base() {
  static const Dataset d = testing::SyntheticDataset(1.5, 0.01, 11);
  return d;
}

std::string Write(const testing::TempDir& dir,
                  const std::string& name,
                  double force_factor,
                  double profile_factor) {
  Dataset d = Base();
  for (auto& channel : d.record.contact_force)
    for (double& x : channel) x *= force_factor;
  for (double& r : d.irregularity->values) r *= profile_factor;
  return dir.File(name, DatasetToJson(d).dump() + "\n");
}

std::vector<std::string> With(std::vector<std::string> args,
                              const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST(PlausibilityChecks, FitProfileAndBatchRefuseUnitMistakes) {
  const testing::TempDir dir("railid_plausibility");
  const std::string kn = Write(dir, "kn.json", 1e-3, 1.0);
  const std::string mm = Write(dir, "mm.json", 1.0, 1e3);
  const std::vector<std::string> quick = testing::BatchFitOptions();
  struct Case {
    std::string dataset, unit;
  };
  for (const Case& c : {Case{kn, "forces look like kN"},
                        Case{mm, "the irregularity looks like mm"}}) {
    SCOPED_TRACE(c.dataset);
    const RunResult fit = RunIdentify(
        With({"fit", c.dataset, "--out", dir.Path("fit.json")}, quick));
    EXPECT_EQ(fit.exit_code, 2);
    EXPECT_THAT(fit.err, HasSubstr(c.dataset + ": "));
    EXPECT_THAT(fit.err, HasSubstr(c.unit));
    EXPECT_FALSE(std::filesystem::exists(dir.Path("fit.json")));

    const RunResult profile = RunIdentify({"profile",
                                           c.dataset,
                                           "--free",
                                           "s",
                                           "--window",
                                           "30",
                                           "--step",
                                           "30",
                                           "--out",
                                           dir.Path("profile.json")});
    EXPECT_EQ(profile.exit_code, 2);
    EXPECT_THAT(profile.err, HasSubstr(c.unit));
    EXPECT_FALSE(std::filesystem::exists(dir.Path("profile.json")));

    const std::string list = dir.File("list.txt", c.dataset + "\n");
    const RunResult batch = RunIdentify(
        With({"batch", list, "--out", dir.Path("batch"), "-q"}, quick));
    EXPECT_EQ(batch.exit_code, 2);
    EXPECT_THAT(batch.err, HasSubstr(c.unit));
    EXPECT_FALSE(std::filesystem::exists(dir.Path("batch/batch.json")));
  }
}

// A bundled record (50 m/s) with the speed of its parameter set 30 % low
// (its profile still covers the wheels): refused before the fit, the
// wheelbase notches naming the record's speed.
TEST(PlausibilityChecks, FitRefusesASpeedTheRecordContradicts) {
  const testing::TempDir dir("railid_plausibility");
  Dataset d = LoadDatasetFile(
      RAILID_SOURCE_DIR
      "/datasets/synthetic/manchester_ballasted_german_low_50ms_noise0.json");
  d.params.v = 35.0;
  d.truth.clear();
  d.fit.reset();
  const std::string path =
      dir.File("slow.json", DatasetToJson(d).dump() + "\n");
  const RunResult fit =
      RunIdentify({"fit", path, "--free", "s", "-q", "--out", dir.Path("f")});
  EXPECT_EQ(fit.exit_code, 2);
  EXPECT_THAT(fit.err, HasSubstr(path + ": /params/v: the speed looks wrong"));
  EXPECT_THAT(fit.err, HasSubstr("the parameter set says v = 35 m/s"));
  EXPECT_THAT(
      fit.err,
      ::testing::ContainsRegex("sit where v = (49\\.[5-9]|50\\.[0-4])"));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("f")));
}

TEST(PlausibilityChecks, NoCheckFitsAnywayAndTheResultSaysSo) {
  const testing::TempDir dir("railid_plausibility");
  const std::string kn = Write(dir, "kn.json", 1e-3, 1.0);
  const RunResult fit = RunIdentify(
      With({"fit", kn, "--no-check", "-q", "--out", dir.Path("fit.json")},
           testing::BatchFitOptions()));
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  const nlohmann::json j =
      nlohmann::json::parse(testing::ReadFile(dir.Path("fit.json")));
  EXPECT_EQ(j.at("plausibility_checks"), "skipped");
  // A checked fit of the same record in N does not carry the key.
  const std::string n = Write(dir, "n.json", 1.0, 1.0);
  ASSERT_EQ(RunIdentify(With({"fit", n, "-q", "--out", dir.Path("n.fit.json")},
                             testing::BatchFitOptions()))
                .exit_code,
            0);
  EXPECT_FALSE(nlohmann::json::parse(testing::ReadFile(dir.Path("n.fit.json")))
                   .contains("plausibility_checks"));
}

}  // namespace plausibility_command_test
}  // namespace railid
