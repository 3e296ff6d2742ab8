// SPDX-License-Identifier: MIT
// `identify modes`, `identify stability` and `identify free` through the real
// binary: results on stdout (or --out), bad options and files give exit
// code 2 with a message naming them, and nothing is written then.
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace spectrum_commands_test {

using nlohmann::json;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kManchester = std::string(RAILID_SOURCE_DIR) +
                                "/datasets/params/manchester_ballasted.json";
const std::string kInitial = R"({"format": "railid-initial/1",
  "displacement": {"z03": 0.01, "psi3": 1e-4}, "velocity": {"Z1": -0.05}})";

TEST(IdentifyModes, PrintsACertifiedSpectrum) {
  const RunResult r =
      RunIdentify({"modes", "-q", "--params", kManchester, "--fmax", "100"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const json j = json::parse(r.out);
  EXPECT_EQ(j["format"], "railid-modes/1");
  EXPECT_TRUE(j["certified"].get<bool>());
  EXPECT_EQ(j["certified_count"], j["found_count"]);
  ASSERT_GE(j["modes"].size(), 6u);
  for (const auto& m : j["modes"]) {
    EXPECT_LE(m["frequency_hz"].get<double>(), 100.0);
    EXPECT_LT(m["w"][0].get<double>(), 0.0);
    EXPECT_TRUE(m["shape"].contains("psi3"));
    EXPECT_EQ(m["contact_force"].size(), 4u);
  }
  EXPECT_LE(j["region"]["im"][1].get<double>(), 2 * M_PI * 100.0 + 1e-9);
}

TEST(IdentifyModes, SummaryGoesToStderrAndOutToTheFile) {
  TempDir dir("railid_modes");
  const std::string out = dir.Path("modes.json");
  const RunResult r = RunIdentify(
      {"modes", "--params", kManchester, "--fmax", "20", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("carbody_bounce"));
  EXPECT_THAT(r.err, HasSubstr("certified count"));
  EXPECT_EQ(json::parse(railid::testing::ReadFile(out))["format"],
            "railid-modes/1");
}

TEST(IdentifyStability, StatesThatNoModeBecomesUnstable) {
  const RunResult r = RunIdentify({"stability",
                                   "-q",
                                   "--params",
                                   kManchester,
                                   "--vmin",
                                   "10",
                                   "--vmax",
                                   "60",
                                   "--steps",
                                   "2",
                                   "--fmax",
                                   "20"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["format"], "railid-stability/1");
  EXPECT_TRUE(j["critical_speed"].is_null());
  EXPECT_THAT(j["statement"].get<std::string>(), HasSubstr("no mode"));
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_EQ(j["points"][1]["v"], 60.0);
}

TEST(IdentifyFree, WritesTimeHistoriesThatStartAtTheInitialConditions) {
  TempDir dir("railid_free");
  const std::string ic = dir.File("ic.json", kInitial);
  const RunResult r = RunIdentify({"free",
                                   "-q",
                                   "--params",
                                   kManchester,
                                   "--initial",
                                   ic,
                                   "--duration",
                                   "0.1",
                                   "--rate",
                                   "100"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["format"], "railid-free/1");
  EXPECT_EQ(j["time"].size(), 11u);
  EXPECT_EQ(j["modal_terms"], 20);
  EXPECT_LT(j["initial_condition_residual"].get<double>(), 1e-9);
  EXPECT_EQ(j["contact_force"].size(), 4u);
  EXPECT_EQ(j["coordinates"]["Z1"].size(), 11u);
}

TEST(IdentifyFrf, PrintsFourContactForcesPerFrequency) {
  const RunResult r =
      RunIdentify({"frf", "--params", kManchester, "--freq", "3,45,700"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["format"], "railid-frf/1");
  ASSERT_EQ(j["frequency_hz"].size(), 3u);
  ASSERT_EQ(j["contact_force"][1].size(), 4u);
  const double re = j["contact_force"][1][0][0],
               im = j["contact_force"][1][0][1];
  EXPECT_GT(std::hypot(re, im), 1e8);  // near the wheelset-track resonance
  const RunResult grid = RunIdentify({"frf",
                                      "--params",
                                      kManchester,
                                      "--fmin",
                                      "1",
                                      "--fmax",
                                      "2",
                                      "--n",
                                      "5"});
  ASSERT_EQ(grid.exit_code, 0) << grid.err;
  EXPECT_EQ(json::parse(grid.out)["frequency_hz"].size(), 5u);
}

struct BadCall {
  const char* name;
  std::vector<std::string>
      args;             // "IC" is replaced by an initial-conditions file
  std::string initial;  // its contents
  std::vector<std::string> expected;
};

std::vector<BadCall> BadCalls() {
  const std::string good = kInitial;
  return {
      {"NegativeFmax",
       {"modes", "--params", kManchester, "--fmax", "-5"},
       "",
       {"--fmax", "Hz"}},
      {"ReMinAboveReMax",
       {"modes", "--params", kManchester, "--re-min", "10", "--re-max", "-10"},
       "",
       {"--re-min"}},
      {"MissingParamsFile",
       {"modes", "--params", "/nonexistent/p.json"},
       "",
       {"/nonexistent/p.json"}},
      {"VmaxBelowVmin",
       {"stability", "--params", kManchester, "--vmin", "50", "--vmax", "10"},
       "",
       {"--vmax", "m/s"}},
      {"TooFewSteps",
       {"stability",
        "--params",
        kManchester,
        "--vmin",
        "0",
        "--vmax",
        "10",
        "--steps",
        "1"},
       "",
       {"--steps"}},
      {"NegativeSpeed",
       {"stability", "--params", kManchester, "--vmin", "-1", "--vmax", "10"},
       "",
       {"--vmin"}},
      {"ZeroDuration",
       {"free",
        "--params",
        kManchester,
        "--initial",
        "IC",
        "--duration",
        "0",
        "--rate",
        "10"},
       good,
       {"--duration", " s"}},
      {"ZeroRate",
       {"free",
        "--params",
        kManchester,
        "--initial",
        "IC",
        "--duration",
        "1",
        "--rate",
        "0"},
       good,
       {"--rate", "Hz"}},
      {"InitialUnknownCoordinate",
       {"free",
        "--params",
        kManchester,
        "--initial",
        "IC",
        "--duration",
        "1",
        "--rate",
        "10"},
       R"({"format": "railid-initial/1", "displacement": {"Z5": 0.1}})",
       {"/displacement", "Z5"}},
      {"InitialWrongFormat",
       {"free",
        "--params",
        kManchester,
        "--initial",
        "IC",
        "--duration",
        "1",
        "--rate",
        "10"},
       R"({"format": "railid-initial/2"})",
       {"/format", "railid-initial/1"}},
      {"InitialNotANumber",
       {"free",
        "--params",
        kManchester,
        "--initial",
        "IC",
        "--duration",
        "1",
        "--rate",
        "10"},
       R"({"format": "railid-initial/1", "velocity": {"psi1": "fast"}})",
       {"/velocity/psi1", "rad/s"}},
      {"FrfNoFrequencies",
       {"frf", "--params", kManchester},
       "",
       {"--freq", "Hz"}},
      {"FrfNegativeFrequency",
       {"frf", "--params", kManchester, "--freq", "3,-1"},
       "",
       {"--freq"}},
      {"FrfBothForms",
       {"frf",
        "--params",
        kManchester,
        "--freq",
        "3",
        "--fmin",
        "1",
        "--fmax",
        "2",
        "--n",
        "3"},
       "",
       {"--freq"}},
      {"FrfStandingVehicle",
       {"frf", "--params", "V0", "--freq", "3"},
       "",
       {"/v", "m/s"}},
      {"InitialSyntax",
       {"free",
        "--params",
        kManchester,
        "--initial",
        "IC",
        "--duration",
        "1",
        "--rate",
        "10"},
       R"({"format": )",
       {"line 1"}},
  };
}

class SpectrumCommandBadInput : public ::testing::TestWithParam<BadCall> {};

TEST_P(SpectrumCommandBadInput, ExitsTwoNamingTheCulpritAndWritesNothing) {
  const BadCall& c = GetParam();
  TempDir dir("railid_bad");
  std::vector<std::string> args = c.args;
  for (std::string& a : args) {
    if (a == "IC") a = dir.File("ic.json", c.initial);
    if (a == "V0") {
      json p = json::parse(railid::testing::ReadFile(kManchester));
      p["v"] = 0;
      a = dir.File("v0.json", p.dump());
    }
  }
  const std::string out = dir.Path("out.json");
  args.push_back("--out");
  args.push_back(out);
  const RunResult r = RunIdentify(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("identify: error: "));
  for (const std::string& word : c.expected)
    EXPECT_THAT(r.err, HasSubstr(word));
  EXPECT_FALSE(std::filesystem::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Table,
                         SpectrumCommandBadInput,
                         ::testing::ValuesIn(BadCalls()),
                         [](const auto& info) {
                           return std::string(info.param.name);
                         });

}  // namespace spectrum_commands_test
