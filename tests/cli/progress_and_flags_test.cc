// SPDX-License-Identifier: MIT
// One CLI (issue 19): --version, "did you mean" for subcommands and
// parameter names, -q / -v / --v on the commands, and progress lines on a
// stderr that is a file (not a terminal) for every long command, with the
// result on stdout unchanged by them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace progress_and_flags_test {

using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSourceDir = RAILID_SOURCE_DIR;
const std::string kManchester =
    kSourceDir + "/datasets/params/manchester_ballasted.json";
const std::string kRough =
    kSourceDir + "/datasets/irregularity/german_low_rough.json";
const std::string kDataset =
    kSourceDir +
    "/datasets/synthetic/manchester_ballasted_german_high_60ms_noise2.json";

// Lines of `text` that start with `prefix`.
int LinesStartingWith(const std::string& text, const std::string& prefix) {
  int n = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    if (text.compare(at, prefix.size(), prefix) == 0) ++n;
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return n;
}

TEST(IdentifyVersion, NamesTheBuildAndEveryDependency) {
  const RunResult r = RunIdentify({"--version"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, HasSubstr("identify (railid) 0.1.0\n"));
  // The commit at configure time: hexadecimal (maybe "-dirty"), or unknown
  // outside a git checkout.
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex("\ncommit +([0-9a-f]{7,40}(-dirty)?|unknown) ")))
      << r.out;
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex("\ncompiler +(GCC|clang) [0-9]+\\.[0-9]+")))
      << r.out;
  for (const char* dependency : {"Eigen +3\\.4\\.",
                                 "Ceres +2\\.[0-9]+\\.",
                                 "NLopt +2\\.[0-9]+\\.",
                                 "nlohmann-json +3\\.[0-9]+\\.",
                                 "CLI11 +2\\.[0-9]+\\."}) {
    EXPECT_TRUE(std::regex_search(r.out, std::regex(dependency)))
        << dependency << " in\n"
        << r.out;
  }
}

TEST(IdentifyDidYouMean, ASubcommandTypoNamesTheSubcommand) {
  const RunResult r = RunIdentify({"fitt", kDataset});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err,
              HasSubstr("\"fitt\" is not a subcommand (did you mean "
                        "fit?)"));
  const RunResult unknown = RunIdentify({"xyzzy"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, Not(HasSubstr("did you mean")));
  EXPECT_THAT(unknown.err, HasSubstr("expected one of static, modes"));
}

TEST(IdentifyDidYouMean, AProductOfParametersNamesItsFactors) {
  const TempDir dir("railid_dym");
  const RunResult simulate = RunIdentify({"simulate",
                                          "--params",
                                          kManchester,
                                          "--irregularity",
                                          kRough,
                                          "--duration",
                                          "0.5",
                                          "--free",
                                          "EI",
                                          "--out",
                                          dir.Path("d.json")});
  EXPECT_EQ(simulate.exit_code, 2);
  EXPECT_THAT(simulate.err,
              HasSubstr("--free: \"EI\" is not one of the 43 paper parameters "
                        "(did you mean E and I?)"));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("d.json")));
  const RunResult fit = RunIdentify({"fit", kDataset, "--free", "s,kh"});
  EXPECT_EQ(fit.exit_code, 2);
  EXPECT_THAT(fit.err,
              HasSubstr("\"kh\" is not one of the 43 paper "
                        "parameters nor dx_irregularity (did you "
                        "mean kH?)"));
  const RunResult start = RunIdentify({"fit", kDataset, "--start", "rhoA=120"});
  EXPECT_EQ(start.exit_code, 2);
  EXPECT_THAT(start.err, HasSubstr("(did you mean rho and A?)"));
}

TEST(IdentifyFlags, QuietSilencesEveryQuickCommandAndKeepsStdout) {
  const std::vector<std::vector<std::string>> commands = {
      {"static", "--params", kManchester},
      {"modes", "--params", kManchester, "--fmax", "20"},
      {"frf", "--params", kManchester, "--freq", "3,45"},
      {"simulate",
       "--params",
       kManchester,
       "--irregularity",
       kRough,
       "--duration",
       "0.5",
       "--rate",
       "512"},
  };
  for (std::vector<std::string> args : commands) {
    const RunResult loud = RunIdentify(args);
    ASSERT_EQ(loud.exit_code, 0) << args[0] << ": " << loud.err;
    EXPECT_NE(loud.err, "") << args[0];
    args.push_back("-q");
    const RunResult quiet = RunIdentify(args);
    ASSERT_EQ(quiet.exit_code, 0) << args[0] << ": " << quiet.err;
    EXPECT_EQ(quiet.err, "") << args[0];
    EXPECT_EQ(quiet.out, loud.out) << args[0];
  }
}

TEST(IdentifyFlags, SpeedOverrideOnTheParameterCommands) {
  const RunResult modes = RunIdentify(
      {"modes", "-q", "--params", kManchester, "--fmax", "20", "--v", "30"});
  ASSERT_EQ(modes.exit_code, 0) << modes.err;
  EXPECT_EQ(nlohmann::json::parse(modes.out)["v"], 30.0);
  const RunResult frf = RunIdentify(
      {"frf", "-q", "--params", kManchester, "--freq", "3", "--v", "70"});
  ASSERT_EQ(frf.exit_code, 0) << frf.err;
  EXPECT_EQ(nlohmann::json::parse(frf.out)["v"], 70.0);
  // Another speed, another response (the wheelbase filter moves).
  const RunResult frf50 =
      RunIdentify({"frf", "-q", "--params", kManchester, "--freq", "3"});
  EXPECT_NE(nlohmann::json::parse(frf50.out)["contact_force"],
            nlohmann::json::parse(frf.out)["contact_force"]);
  for (const char* command : {"static", "modes", "frf"}) {
    std::vector<std::string> args = {
        command, "--params", kManchester, "--v", "-3"};
    if (std::string(command) == "frf") {
      args.push_back("--freq");
      args.push_back("3");
    }
    const RunResult bad = RunIdentify(args);
    EXPECT_EQ(bad.exit_code, 2) << command;
    EXPECT_THAT(bad.err, HasSubstr("--v: -3 is out of range")) << command;
  }
}

// A study of ride against wheel force with a small budget (about 2 s).
std::string SmallStudy(const TempDir& dir) {
  nlohmann::json j = nlohmann::json::parse(
      ReadFile(kSourceDir + "/datasets/studies/ride_vs_wheel_force.json"));
  j["params"] = kManchester;
  j["algorithm"] = {{"name", "GN_ISRES"}, {"max_evaluations", 30}, {"seed", 1}};
  return dir.File("study.json", j.dump());
}

TEST(IdentifyProgress, EveryLongCommandReportsOnAStderrThatIsAFile) {
  const TempDir dir("railid_progress");
  const std::string study = SmallStudy(dir);
  struct Case {
    std::vector<std::string> args;
    std::string prefix;  // of a progress line
    std::string what;    // in it
  };
  const std::vector<Case> cases = {
      {{"simulate",
        "--params",
        kManchester,
        "--irregularity",
        kRough,
        "--engine",
        "fe",
        "--duration",
        "0.25",
        "--rate",
        "512"},
       "identify simulate: FE: simulated ",
       "(the record starts at "},
      {{"tune", study}, "identify tune: ", " evaluations, best objective "},
      {{"sweep", study, "--grid", "secondary_s=2", "secondary_k=2"},
       "identify sweep: ",
       "/4 points, "},
      {{"stability",
        "--params",
        kManchester,
        "--fmax",
        "20",
        "--vmin",
        "10",
        "--vmax",
        "50",
        "--steps",
        "3"},
       "identify stability: ",
       "/3 speeds, "},
  };
  for (const Case& c : cases) {
    const RunResult r = RunIdentify(c.args);
    ASSERT_EQ(r.exit_code, 0) << c.args[0] << ": " << r.err;
    // The first report at once and the last state at the end: at least
    // two lines, each a line of its own (no carriage returns in a file).
    EXPECT_GE(LinesStartingWith(r.err, c.prefix), 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.what)) << r.err;
    EXPECT_THAT(r.err, Not(HasSubstr("\r"))) << c.args[0];
    std::vector<std::string> quiet = c.args;
    quiet.push_back("-q");
    const RunResult q = RunIdentify(quiet);
    ASSERT_EQ(q.exit_code, 0) << c.args[0] << ": " << q.err;
    EXPECT_EQ(q.err, "") << c.args[0];
    EXPECT_EQ(q.out, r.out) << c.args[0] << ": progress reached stdout";
  }
}

TEST(IdentifyProgress, FitNamesItsStagesAndVerbosePrintsEveryIteration) {
  const RunResult normal = RunIdentify({"fit", kDataset, "--method", "local"});
  ASSERT_EQ(normal.exit_code, 0) << normal.err;
  const RunResult verbose =
      RunIdentify({"fit", kDataset, "--method", "local", "-v"});
  ASSERT_EQ(verbose.exit_code, 0) << verbose.err;
  EXPECT_EQ(verbose.out, normal.out);
  // Both Ceres stages, by name and with the cost's unit.
  EXPECT_THAT(verbose.err,
              HasSubstr("local band-power (dimensionless) stage: iter   0"));
  EXPECT_THAT(verbose.err, HasSubstr("local record (N^2) stage: iter   0"));
  EXPECT_THAT(verbose.err, HasSubstr("local record (N^2) stage: iter   1"));
  // Without -v: the first report and the last state (and one every few
  // seconds in between), on their own lines.
  EXPECT_GE(LinesStartingWith(normal.err, "identify fit: local "), 2);
  EXPECT_THAT(normal.err, Not(HasSubstr("\r")));
  EXPECT_GT(LinesStartingWith(verbose.err, "identify fit: local "),
            LinesStartingWith(normal.err, "identify fit: local "));
  // -q: no progress; the warning that the estimate's model record is
  // tensile stays (it is about the result's validity).
  const RunResult quiet =
      RunIdentify({"fit", kDataset, "--method", "local", "-q"});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, normal.out);
  EXPECT_EQ(LinesStartingWith(quiet.err, "identify fit: local "), 0);
}

}  // namespace progress_and_flags_test
}  // namespace railid
