// SPDX-License-Identifier: MIT
// Same input and seed, same bytes: `identify simulate`, a global fit with a
// stochastic NLopt algorithm and `identify tune` run twice give identical
// output files, and every result records the seeds that made it. (`identify
// sweep` with -j 1 and -j 2: design_commands_test.cc.)

// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace determinism_test {

using nlohmann::json;
using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;

const std::string kSource = RAILID_SOURCE_DIR;
const std::string kParams =
    kSource + "/datasets/params/manchester_ballasted.json";
const std::string kIrregularity =
    kSource + "/datasets/irregularity/german_low_rough.json";

std::vector<std::string> SimulateArgs(const std::string& seed) {
  return {"simulate",
          "-q",
          "--params",
          kParams,
          "--irregularity",
          kIrregularity,
          "--duration",
          "1",
          "--rate",
          "256",
          "--noise",
          "5%",
          "--seed",
          seed,
          "--free",
          "s,k"};
}

TEST(Determinism, SimulateIsByteIdenticalAndRecordsItsSeeds) {
  const RunResult a = RunIdentify(SimulateArgs("7"));
  const RunResult b = RunIdentify(SimulateArgs("7"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const json generator = json::parse(a.out)["generator"];
  EXPECT_EQ(generator["program"], "identify simulate");
  EXPECT_EQ(generator["engine"], "exact");
  EXPECT_EQ(generator["noise_seed"], 7);
  const json spec = json::parse(ReadFile(kIrregularity));
  EXPECT_EQ(generator["irregularity_seed"], spec["seed"]);
  EXPECT_GT(generator["noise_sigma"].get<double>(), 0.0);
  // The seed matters: another one gives another record.
  const RunResult c = RunIdentify(SimulateArgs("8"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(json::parse(c.out)["record"], json::parse(a.out)["record"]);
}

TEST(Determinism, GlobalFitWithAStochasticSearchIsByteIdentical) {
  const TempDir dir("railid_determinism");
  const RunResult simulated = RunIdentify(SimulateArgs("7"));
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const std::string dataset = dir.File("d.json", simulated.out);
  const auto fit = [&](const std::string& seed) {
    return RunIdentify({"fit",
                        dataset,
                        "-q",
                        "--method",
                        "global",
                        "--algorithm",
                        "crs2_lm",
                        "--evaluations",
                        "60",
                        "--bounds",
                        "s=3e7:3e8,k=1e3:1e6",
                        "--start",
                        "s=5e7,k=2e5",
                        "--seed",
                        seed});
  };
  const RunResult a = fit("3");
  const RunResult b = fit("3");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const json result = json::parse(a.out);
  EXPECT_EQ(result["seed"], 3);
  EXPECT_EQ(result["method"], "global");
  EXPECT_EQ(result["global"]["algorithm"], "crs2_lm");
  // CRS2 draws its population from the seed: another seed, another search.
  const RunResult c = fit("4");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(json::parse(c.out)["global"]["best"], result["global"]["best"]);
}

TEST(Determinism, TuneIsByteIdenticalAndRecordsItsSeed) {
  const TempDir dir("railid_determinism");
  const std::string study = dir.File("study.json",
                                     R"({
    "format": "railid-study/1", "params": ")" +
                                         kParams + R"(",
    "variables": {"secondary_k": {"set": ["k5", "k6"], "bounds": [5e3, 2e5]}},
    "objective": {"maximize": "min_damping_ratio", "band_hz": [0, 3]},
    "speeds": [50],
    "algorithm": {"name": "GN_ISRES", "max_evaluations": 40, "seed": 5}})");
  const RunResult a = RunIdentify({"tune", study, "-q"});
  const RunResult b = RunIdentify({"tune", study, "-q"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(json::parse(a.out)["algorithm"]["seed"], 5);
}

}  // namespace determinism_test
