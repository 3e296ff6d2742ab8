// SPDX-License-Identifier: MIT
// identify tune and identify sweep through the real binary: the optimum's
// min_damping_ratio recomputed by `identify modes` (test 2), the critical
// speed against `identify stability` (test 4), -j 1 versus -j 2 (test 5),
// and bad input (exit 2, nothing written).
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "railid/io/params_json.h"
#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace design_commands_test {

using nlohmann::json;
using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kParams =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";

// Secondary damping for the carbody modes' damping at two speeds, with the
// carbody bounce frequency constrained.
std::string DampingStudy() {
  return R"({"format": "railid-study/1", "params": ")" + kParams + R"(",
  "variables": {"secondary_k": {"set": ["k5", "k6"], "bounds": [5e3, 2e5]},
                "secondary_s": {"set": ["s5", "s6"], "bounds": [3e5, 2e6]}},
  "objective": {"maximize": "min_damping_ratio", "band_hz": [0, 3]},
  "constraints": [{"quantity": "carbody_bounce_hz", "band_hz": [0, 3],
                   "min": 0.9, "max": 1.1}],
  "speeds": [30, 60],
  "algorithm": {"name": "GN_ISRES", "max_evaluations": 200, "seed": 3,
                "refine": "LN_COBYLA", "refine_evaluations": 60}})";
}

TEST(TuneCommand, OptimumRecomputedByIdentifyModes) {
  const TempDir dir;
  const std::string study = dir.File("study.json", DampingStudy());
  const RunResult r =
      RunIdentify({"tune", study, "--out", dir.Path("r.json"), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json result = json::parse(ReadFile(dir.Path("r.json")));
  EXPECT_EQ(result["format"], "railid-tune/1");
  ASSERT_TRUE(result["feasible"]["after"].get<bool>());
  const json& after = result["objective"]["terms"][0]["after"];
  const json& bounce = result["constraints"][0]["after"];
  for (std::size_t i = 0; i < 2; ++i) {
    json params = result["params"];
    params["v"] = after["speeds"][i];
    const std::string p = dir.File("p.json", params.dump());
    const RunResult modes =
        RunIdentify({"modes", "--params", p, "--fmax", "3", "-q"});
    ASSERT_EQ(modes.exit_code, 0) << modes.err;
    const json m = json::parse(modes.out);
    double least = INFINITY, bounce_hz = NAN;
    for (const json& mode : m["modes"]) {
      least = std::min(least, mode["damping_ratio"].get<double>());
      if (mode["name"] == "carbody_bounce" && std::isnan(bounce_hz))
        bounce_hz = mode["frequency_hz"].get<double>();
    }
    EXPECT_DOUBLE_EQ(least, after["values"][i].get<double>());
    EXPECT_DOUBLE_EQ(bounce_hz, bounce["values"][i].get<double>());
    EXPECT_GE(bounce_hz, 0.9);
    EXPECT_LE(bounce_hz, 1.1);
  }
  EXPECT_EQ(result["history"]["objective"].size(),
            result["evaluations"].get<std::size_t>());
}

TEST(SweepCommand, CriticalSpeedAgreesWithIdentifyStability) {
  const TempDir dir;
  Parameters<double> heavy = LoadParametersFile(kParams);
  for (double& m : heavy.vehicle.m) m = 6000.0;
  heavy.track.k = 0.05 * 2.0 * std::sqrt(heavy.track.s * Derive(heavy).rhoA);
  const std::string p = dir.File("heavy.json", ParametersToJson(heavy).dump());
  const std::string study = dir.File("s.json", R"({"format": "railid-study/1",
    "params": "heavy.json",
    "variables": {"unsprung": {"set": ["m1", "m2", "m3", "m4"],
                               "bounds": [1813, 6000]}},
    "objective": {"maximize": "critical_speed", "speed_range": [700, 1100],
                  "steps": 5},
    "speeds": [50]})");
  const RunResult r =
      RunIdentify({"sweep", study, "--grid", "unsprung=2", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json sweep = json::parse(r.out);
  const json& values = sweep["quantities"][0]["values"];
  // Heavy wheelsets (the upper bound, the study's params): finite.
  const RunResult st = RunIdentify({"stability",
                                    "--params",
                                    p,
                                    "--vmin",
                                    "700",
                                    "--vmax",
                                    "1100",
                                    "--steps",
                                    "5",
                                    "-q"});
  ASSERT_EQ(st.exit_code, 0) << st.err;
  const json stability = json::parse(st.out);
  ASSERT_TRUE(stability.contains("critical_speed"));
  EXPECT_DOUBLE_EQ(values[1].get<double>(),
                   stability["critical_speed"].get<double>());
  EXPECT_GT(values[1].get<double>(), Derive(heavy).v_cr);
}

TEST(SweepCommand, OneAndTwoThreadsGiveTheSameDocument) {
  const TempDir dir;
  const std::string study = dir.File("study.json", DampingStudy());
  const RunResult one = RunIdentify({"sweep",
                                     study,
                                     "--grid",
                                     "secondary_k=4",
                                     "secondary_s=3",
                                     "-j",
                                     "1",
                                     "-q"});
  const RunResult two = RunIdentify({"sweep",
                                     study,
                                     "--grid",
                                     "secondary_k=4",
                                     "secondary_s=3",
                                     "-j",
                                     "2",
                                     "-q"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(json::parse(one.out)["objective"].size(), 12u);
  // Byte for byte: no timing or thread count in the document.
  EXPECT_EQ(one.out, two.out);
}

TEST(DesignCommands, BadInputExitsTwoAndWritesNothing) {
  const TempDir dir;
  const std::string study = dir.File(
      "bad.json", R"({"format": "railid-study/1", "params": "nowhere.json"})");
  RunResult r = RunIdentify({"tune", study, "--out", dir.Path("r.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.json"));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("r.json")));
  const std::string good = dir.File("good.json", DampingStudy());
  r = RunIdentify(
      {"sweep", good, "--grid", "secondary_q=3", "--out", dir.Path("r.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("secondary_q"));
  r = RunIdentify({"sweep", good, "--grid", "secondary_k=x"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("VARIABLE=POINTS"));
  r = RunIdentify({"sweep", good, "--grid", "secondary_k=3", "-j", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.Path("r.json")));
}

}  // namespace design_commands_test
}  // namespace railid
