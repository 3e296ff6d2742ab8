// SPDX-License-Identifier: MIT
// `identify batch` through the real binary, against `identify fit` run on
// each dataset (a separate process and code path) and the known truth of the
// synthetic records; -j 1 and -j 2 write the same bytes; bad input fails
// with exit code 2 before anything is written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "testing/batch_fixtures.h"
#include "testing/cli_runner.h"
#include "testing/synthetic_dataset.h"
#include "testing/test_util.h"

namespace railid {
namespace batch_command_test {

using ::testing::HasSubstr;
using testing::RunIdentify;
using testing::RunResult;

// The fitted values are unbiased with calibrated standard errors
// (docs/identification.md sec. 9): 5 standard errors leave a false alarm
// probability of 6e-7 per parameter.
constexpr double kTruthStandardErrors = 5.0;

std::vector<std::string> BatchArgs(const std::string& list,
                                   const std::string& out,
                                   const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"batch", list, "--out", out, "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  const std::vector<std::string> fit = testing::BatchFitOptions();
  args.insert(args.end(), fit.begin(), fit.end());
  return args;
}

TEST(IdentifyBatch, EachResultIsWhatIdentifyFitWritesAndRecoversTheTruth) {
  const testing::TempDir dir("railid_batch_cli");
  const std::string list = testing::WriteBatchCampaign(dir);
  const RunResult batch = RunIdentify(BatchArgs(list, dir.Path("out"), {}));
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  EXPECT_EQ(batch.err, "");  // -q
  const std::vector<std::string> datasets = testing::BatchCampaignDatasets(dir);
  const char* stems[] = {"a", "b", "c"};
  const Parameters<double> truth = testing::SyntheticTruth();
  const std::map<std::string, double> truth_values = {{"s", truth.track.s},
                                                      {"k", truth.track.k}};
  for (int i = 0; i < 3; ++i) {
    const std::string reference = dir.Path(std::string(stems[i]) + ".ref.json");
    std::vector<std::string> args = {
        "fit", datasets[i], "--out", reference, "-q"};
    const std::vector<std::string> fit = testing::BatchFitOptions();
    args.insert(args.end(), fit.begin(), fit.end());
    const RunResult single = RunIdentify(args);
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const std::string result = testing::ReadFile(
        dir.Path("out/" + std::string(stems[i]) + ".fit.json"));
    EXPECT_EQ(result, testing::ReadFile(reference)) << stems[i];
    const nlohmann::json j = nlohmann::json::parse(result);
    EXPECT_EQ(j["dataset"], datasets[i]);
    for (const auto& [name, value] : truth_values) {
      const nlohmann::json& estimate = j.at("estimates").at(name);
      const nlohmann::json& error = j.at("std_error").at(name);
      ASSERT_TRUE(estimate.is_number() && error.is_number())
          << stems[i] << " " << name << ": " << estimate << " +- " << error;
      EXPECT_NEAR(estimate.get<double>(),
                  value,
                  kTruthStandardErrors * error.get<double>())
          << stems[i] << " " << name;
    }
  }
  const nlohmann::json summary =
      nlohmann::json::parse(testing::ReadFile(dir.Path("out/batch.json")));
  EXPECT_EQ(summary["format"], "railid-batch/1");
  EXPECT_EQ(summary["list"], list);
  EXPECT_EQ(summary["count"], 3);
  EXPECT_EQ(summary["converged"], 3);
  ASSERT_EQ(summary["datasets"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& d = summary["datasets"][i];
    EXPECT_EQ(d["dataset"], datasets[i]);
    EXPECT_EQ(d["output"], std::string(stems[i]) + ".fit.json");
    EXPECT_EQ(d["status"], "converged");
    EXPECT_THAT(d["termination"].get<std::string>(),
                ::testing::StartsWith("CONVERGENCE"));
    EXPECT_EQ(d["seed"], 1);
    EXPECT_FALSE(d.contains("time_s"));  // reproducible: no wall time
  }
}

TEST(IdentifyBatch, OneAndTwoThreadsWriteTheSameFiles) {
  const testing::TempDir dir("railid_batch_cli");
  const std::string list = testing::WriteBatchCampaign(dir);
  const RunResult one =
      RunIdentify(BatchArgs(list, dir.Path("j1"), {"-j", "1"}));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const RunResult two =
      RunIdentify(BatchArgs(list, dir.Path("j2"), {"-j", "2"}));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(testing::ExpectSameResults(dir.Path("j1"), dir.Path("j2")), 4);
}

TEST(IdentifyBatch, BadInputFailsWithExitCodeTwoBeforeWritingAnything) {
  const testing::TempDir dir("railid_batch_cli");
  testing::WriteBatchCampaign(dir);
  const std::string out = dir.Path("out");

  const std::string missing =
      dir.File("data/missing.txt", "a.json\n\nzz.json\n");
  RunResult r = RunIdentify(BatchArgs(missing, out, {}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(missing + ": line 3: dataset \"zz.json\""));

  dir.File("data/broken.json", "{\"format\": \"railid-dataset/1\",");
  const std::string broken =
      dir.File("data/broken.txt", "a.json\nbroken.json\n");
  r = RunIdentify(BatchArgs(broken, out, {}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(dir.Path("data/broken.json")));
  EXPECT_THAT(r.err, HasSubstr("line 2 of " + broken));

  const std::string list = dir.Path("data/list.txt");
  r = RunIdentify(BatchArgs(list, out, {"-j", "0"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("-j: 0: expected 1..256 threads"));

  r = RunIdentify(BatchArgs(list, out, {"--method", "newton"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--method"));

  // A bad free name is found by the fit itself: still nothing written.
  r = RunIdentify({"batch", list, "--out", out, "--free", "s,nosuch", "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("nosuch"));

  EXPECT_FALSE(std::filesystem::exists(out));
}

#if !RAILID_WITH_MPI
TEST(IdentifyBatch, MpiNeedsAnMpiBuild) {
  const testing::TempDir dir("railid_batch_cli");
  const std::string list = testing::WriteBatchCampaign(dir);
  const RunResult r = RunIdentify(BatchArgs(list, dir.Path("out"), {"--mpi"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "identify: error: --mpi: this identify was built without MPI "
            "(configure with -DRAILID_WITH_MPI=ON)\n");
  EXPECT_FALSE(std::filesystem::exists(dir.Path("out")));
}
#endif

}  // namespace batch_command_test
}  // namespace railid
