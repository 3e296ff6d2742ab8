// SPDX-License-Identifier: MIT
// The real `identify` binary: exit codes, stdout/stderr separation and the
// wording of errors, for a table of malformed inputs and the good paths.
// Every bad input must give exit code 2, name the file and the JSON pointer
// on stderr, print nothing on stdout and never create the --out file.

// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build many json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace identify_cli_test {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;
using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSourceDir = RAILID_SOURCE_DIR;
const std::string kManchesterRelative =
    "datasets/params/manchester_ballasted.json";
const std::string kManchester = kSourceDir + "/" + kManchesterRelative;

std::string Replace(std::string text,
                    const std::string& from,
                    const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// ---------------------------------------------------------------------------
// Malformed inputs.

ordered_json Base() { return ordered_json::parse(ReadFile(kManchester)); }

// The Manchester set with the value at `pointer` replaced.
std::function<std::string()> Set(const std::string& pointer,
                                 const ordered_json& value) {
  return [=] {
    ordered_json j = Base();
    j[ordered_json::json_pointer(pointer)] = value;
    return j.dump(2);
  };
}

std::function<std::string()> Erase(const std::string& group,
                                   const std::string& key) {
  return [=] {
    ordered_json j = Base();
    (group.empty() ? j : j[group]).erase(key);
    return j.dump(2);
  };
}

std::function<std::string()> RenameKey(const std::string& group,
                                       const std::string& from,
                                       const std::string& to) {
  return [=] {
    ordered_json j = Base();
    ordered_json& g = group.empty() ? j : j[group];
    g[to] = g[from];
    g.erase(from);
    return j.dump(2);
  };
}

std::function<std::string()> Text(const std::string& text) {
  return [=] { return text; };
}

struct BadInput {
  std::string name;
  // Contents of the --params file; nullptr: the file is not created.
  std::function<std::string()> params;
  // Arguments; "{params}" is replaced by the params path. Empty: the default
  // `static --params {params}`.
  std::vector<std::string> args;
  // Substrings of stderr; "{params}" is replaced by the params path.
  std::vector<std::string> expected;
};

void PrintTo(const BadInput& input, std::ostream* os) { *os << input.name; }

std::vector<BadInput> BadInputs() {
  const std::string p = "{params}: ";
  return {
      {"SyntaxError",
       [] {
         return Replace(Base().dump(2), "\"rho\": 7850,", "\"rho\": 7850");
       },
       {},
       {p + "line 4, column 7: syntax error", "(inside /track)"}},
      {"TruncatedFile",
       [] {
         const std::string text = Base().dump(2);
         return text.substr(0, text.find("\"M1\": ") + 6);
       },
       {},
       {p + "line ", "unexpected end of input", "(inside /vehicle)"}},
      {"EmptyFile", Text(""), {}, {p + "the file is empty"}},
      {"TopLevelNotAnObject",
       [] { return "[" + Base().dump() + "]"; },
       {},
       {p + "expected a JSON object with the parameter set at the top level, "
            "found an array"}},
      {"UnknownTopLevelKey",
       Set("/speed", 50),
       {},
       {p + "unknown key \"speed\"",
        "allowed keys are track, vehicle, contact, v, g"}},
      {"UnknownTrackKey",
       Set("/track/stiffness", 1e8),
       {},
       {p + "/track: unknown key \"stiffness\"",
        "allowed keys are rho, A, I, E, s, k"}},
      {"TypoInVehicleKey",
       RenameKey("vehicle", "Theta3", "Thetta3"),
       {},
       {p + "/vehicle: unknown key \"Thetta3\" (did you mean \"Theta3\"?)"}},
      {"TypoInContactKey",
       RenameKey("contact", "kH", "kh"),
       {},
       {p + "/contact: unknown key \"kh\" (did you mean \"kH\"?)"}},
      {"MissingKey",
       Erase("vehicle", "k6"),
       {},
       {p + "/vehicle/k6: missing key \"k6\"", "N s/m"}},
      {"MissingGroup",
       Erase("", "contact"),
       {},
       {p + "/contact: missing key \"contact\""}},
      {"GroupNotAnObject",
       Set("/track", 1),
       {},
       {p +
        "/track: expected a JSON object with the track parameters, found 1"}},
      {"StringInsteadOfNumber",
       Set("/track/E", "2.1e11"),
       {},
       {p + "/track/E: the string \"2.1e11\" is not a valid Young's modulus",
        "expected a positive number in Pa"}},
      {"Null",
       Set("/vehicle/M3", nullptr),
       {},
       {p + "/vehicle/M3: null is not a valid carbody mass", "in kg"}},
      {"Boolean",
       Set("/contact/sH", true),
       {},
       {p + "/contact/sH: true is not a valid", "in N/m"}},
      {"Array",
       Set("/vehicle/l1", ordered_json::array({1.28})),
       {},
       {p + "/vehicle/l1: an array [1.28] is not a valid", "in m"}},
      {"OverflowToInfinity",
       [] {
         return Replace(Base().dump(2), "\"s\": 94000000.0", "\"s\": 1e999");
       },
       {},
       {p + "/track/s: 1e999 is not a valid foundation stiffness",
        "overflows",
        "in N/m^2"}},
      {"DuplicateKey",
       [] {
         return Replace(Base().dump(), "\"m2\":1813,", "\"m2\":1813,\"m2\":1,");
       },
       {},
       {p + "/vehicle/m2: duplicate key \"m2\""}},
      {"NegativeMass",
       Set("/vehicle/m2", -5),
       {},
       {p +
        "/vehicle/m2: -5 is not a valid wheelset 2 mass: expected a positive "
        "number in kg"}},
      {"ZeroMass",
       Set("/vehicle/M1", 0),
       {},
       {p + "/vehicle/M1: 0 is not a valid bogie 1 mass",
        "positive number in kg"}},
      {"ZeroInertia",
       Set("/vehicle/Theta2", 0),
       {},
       {p + "/vehicle/Theta2: 0 is not a valid bogie 2 pitch inertia",
        "positive number in kg m^2"}},
      {"NegativeYoungsModulus",
       Set("/track/E", -2.1e11),
       {},
       {p + "/track/E: -2", "positive number in Pa"}},
      {"NegativeSecondMoment",
       Set("/track/I", -6.11e-5),
       {},
       {p + "/track/I: -6.11e-05", "positive number in m^4"}},
      {"NegativeArea",
       Set("/track/A", -0.015372),
       {},
       {p + "/track/A: -0.015372", "positive number in m^2"}},
      {"NegativeDensity",
       Set("/track/rho", -7850),
       {},
       {p + "/track/rho: -7850", "positive number in kg/m^3"}},
      {"NegativeFoundationStiffness",
       Set("/track/s", -9.4e7),
       {},
       {p + "/track/s: -94000000.0", "positive number in N/m^2"}},
      {"NegativeTrackDamping",
       Set("/track/k", -1),
       {},
       {p + "/track/k: -1 is not a valid foundation damping",
        "non-negative number in N s/m^2"}},
      {"NegativePrimaryDamping",
       Set("/vehicle/k3", -8000),
       {},
       {p + "/vehicle/k3: -8000", "non-negative number in N s/m"}},
      {"NegativeContactDamping",
       Set("/contact/kH", -1),
       {},
       {p + "/contact/kH: -1", "non-negative number in N s/m"}},
      {"NegativeSpeed",
       Set("/v", -50),
       {},
       {p + "/v: -50 is not a valid vehicle speed",
        "non-negative number in m/s"}},
      {"NegativeArm",
       Set("/vehicle/l1", -1.28),
       {},
       {p + "/vehicle/l1: -1.28", "positive number in m"}},
      {"ZeroGravity",
       Set("/g", 0),
       {},
       {p + "/g: 0 is not a valid gravitational acceleration",
        "positive number in m/s^2"}},
      {"OverlappingBogies",
       [] {
         ordered_json j = Base();
         j["vehicle"]["l5"] = 1.0;
         j["vehicle"]["l6"] = 1.2;
         return j.dump(2);
       },
       {},
       {p + "/vehicle/l5: the bogies overlap", "/vehicle/l6", "2.56 m"}},
      {"ProductOverflows",
       [] {
         ordered_json j = Base();
         j["track"]["E"] = 1e300;
         j["track"]["I"] = 1e300;
         return j.dump(2);
       },
       {},
       {p +
        "/track/E: /track/E and /track/I give a bending stiffness E I of inf "
        "N m^2"}},
      {"UndampedTrackAboveCriticalSpeed",
       [] {
         ordered_json j = Base();
         j["track"]["k"] = 0;
         j["v"] = 800;
         return j.dump(2);
       },
       {},
       {p + "/v: no bounded steady state", "/track/k", "v_cr", "m/s"}},
      {"NonexistentParamsFile",
       nullptr,
       {},
       {p + "cannot open the file: No such file or directory"}},
      {"ParamsIsAFolder",
       nullptr,
       {"static", "--params", "."},
       {".: cannot read the file: Is a directory"}},
      {"UnknownOption",
       Text(ReadFile(kManchester)),
       {"static", "--params", "{params}", "--frobnicate"},
       {"--frobnicate", "--help"}},
      {"MissingParamsOption", nullptr, {"static"}, {"--params is required"}},
      {"MissingParamsValue", nullptr, {"static", "--params"}, {"--params"}},
  };
}

class IdentifyBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(IdentifyBadInput, ExitsTwoNamingFileAndPathWithoutOutput) {
  const BadInput& input = GetParam();
  const TempDir dir("railid_cli");
  const std::string params = dir.Path("params.json");
  if (input.params) dir.File("params.json", input.params());
  std::vector<std::string> args = input.args;
  if (args.empty()) args = {"static", "--params", "{params}"};
  for (std::string& a : args) a = Replace(a, "{params}", params);

  for (const bool with_out : {false, true}) {
    SCOPED_TRACE(with_out ? "with --out" : "to stdout");
    std::vector<std::string> run_args = args;
    const std::string out = dir.Path("out.json");
    // Right after the subcommand, so that a trailing option still lacks
    // its value.
    if (with_out) run_args.insert(run_args.begin() + 1, {"--out", out});
    const RunResult r = RunIdentify(run_args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, StartsWith("identify: error: "));
    for (const std::string& expected : input.expected) {
      EXPECT_THAT(r.err, HasSubstr(Replace(expected, "{params}", params)));
    }
    EXPECT_FALSE(fs::exists(out)) << "--out was created";
    // No temporary left behind either.
    EXPECT_LE(dir.Listing().size(), input.params ? 1u : 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Table,
                         IdentifyBadInput,
                         ::testing::ValuesIn(BadInputs()),
                         [](const auto& info) { return info.param.name; });

TEST(IdentifyBadInputTable, HasAtLeastTwentyCases) {
  EXPECT_GE(BadInputs().size(), 20u);
}

// ---------------------------------------------------------------------------
// Good paths.

TEST(IdentifyStatic, PrintsJsonWhoseContactForcesBalanceTheWeight) {
  const RunResult r =
      RunIdentify({"static", "--params", kManchesterRelative}, kSourceDir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["format"], "railid-static/1");
  ASSERT_EQ(j["contact_force"].size(), 4u);
  double sum = 0.0;
  for (const json& f : j["contact_force"]) sum += f.get<double>();
  const double w = j["total_weight"].get<double>();
  EXPECT_GT(w, 0.0);
  EXPECT_LE(std::abs(sum - w), 1e-12 * w);
  EXPECT_EQ(j["rail_deflection"].size(), 4u);
  EXPECT_EQ(j["body_points"].size(), 6u);
  EXPECT_EQ(j["units"]["contact_force"], "N");
  // The summary goes to stderr.
  EXPECT_THAT(r.err, HasSubstr("contact force [kN]"));
  EXPECT_THAT(r.err, HasSubstr("total weight"));
}

TEST(IdentifyStatic, QuietPrintsNothingOnStderr) {
  const RunResult r = RunIdentify({"static", "-q", "--params", kManchester});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_FALSE(r.out.empty());
}

TEST(IdentifyStatic, EveryShippedParameterSetSolves) {
  for (const auto& entry :
       fs::directory_iterator(kSourceDir + "/datasets/params")) {
    SCOPED_TRACE(entry.path().string());
    const RunResult r =
        RunIdentify({"static", "-q", "--params", entry.path().string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NO_THROW(json::parse(r.out));
  }
}

TEST(IdentifyStatic, OutWritesTheSameJsonAndNothingOnStdout) {
  const RunResult printed =
      RunIdentify({"static", "-q", "--params", kManchester});
  ASSERT_EQ(printed.exit_code, 0);
  const TempDir dir("railid_cli");
  // Replaced, not appended to.
  const std::string out = dir.File("static.json", "stale contents");
  const RunResult r =
      RunIdentify({"static", "--params", kManchester, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(ReadFile(out), printed.out);
  EXPECT_THAT(r.err, HasSubstr("written to " + out));
  EXPECT_EQ(dir.Listing(), std::set<std::string>{"static.json"});
}

TEST(IdentifyStatic, RefusesToOverwriteTheParamsFile) {
  const TempDir dir("railid_cli");
  const std::string original = ReadFile(kManchester);
  const std::string params = dir.File("params.json", original);
  fs::create_symlink(params, dir.Path("link.json"));
  for (const std::string& out : {params,
                                 dir.path() + "/./params.json",
                                 std::string("params.json"),
                                 dir.Path("link.json")}) {
    SCOPED_TRACE(out);
    const RunResult r =
        RunIdentify({"static", "--params", params, "--out", out}, dir.path());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(
        r.err,
        HasSubstr("identify: error: " + out +
                  ": --out: refusing to overwrite input file " + params));
    EXPECT_EQ(ReadFile(params), original);
  }
}

TEST(IdentifyStatic, UnwritableOutIsAnInputError) {
  const RunResult r = RunIdentify({"static",
                                   "--params",
                                   kManchester,
                                   "--out",
                                   "/nonexistent-railid/out.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("/nonexistent-railid/out.json: cannot create"));
}

TEST(IdentifyCommandLine, MissingSubcommandExitsTwo) {
  const RunResult r = RunIdentify({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("identify: error: A subcommand is required"));
}

TEST(IdentifyHelp, HelpGoesToStdoutWithExitZero) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"-h"}, {"static", "--help"}}) {
    const RunResult r = RunIdentify(args);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_THAT(r.out, HasSubstr("static"));
  }
  EXPECT_THAT(RunIdentify({"static", "--help"}).out,
              HasSubstr("--params FILE"));
}

}  // namespace identify_cli_test
