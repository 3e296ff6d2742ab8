// SPDX-License-Identifier: MIT
// Malformed input across every command of the real `identify` binary: each
// case must exit with code 2 before any work, print exactly one error on
// stderr (naming the file and JSON pointer, or CSV line, or option, with the
// offending value and the expected one with its unit), nothing on stdout,
// never create the --out file or a temporary, and leave its inputs as they
// were. identify_cli_test.cc has the parameter-file table; this one covers
// datasets, records, bands, bounds, studies, CSV files, irregularity and
// support files and the options of every command.

// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build many json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace malformed_input_test {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSource = RAILID_SOURCE_DIR;
const std::string kParams =
    kSource + "/datasets/params/manchester_ballasted.json";
const std::string kIrregularity =
    kSource + "/datasets/irregularity/german_low_rough.json";
const std::string kStudy =
    kSource + "/datasets/studies/manchester_damping_stability.json";

// A short synthetic dataset (1 s at 256 Hz, fit block s, k), made once by
// `identify simulate`, which the dataset cases corrupt.
const std::string& DatasetText() {
  static const std::string text = [] {
    const RunResult r = RunIdentify({"simulate",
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
                                     "2%",
                                     "--free",
                                     "s,k"});
    if (r.exit_code != 0) throw std::runtime_error("simulate: " + r.err);
    return r.out;
  }();
  return text;
}

using Contents = std::function<std::string()>;

Contents Dataset(const std::function<void(ordered_json&)>& change) {
  return [=] {
    ordered_json j = ordered_json::parse(DatasetText());
    change(j);
    return j.dump();
  };
}

ordered_json& Channel(ordered_json& j, int wheel) {
  return j["record"]["contact_force"][wheel];
}

// The shipped study with its parameter set named by absolute path.
Contents Study(const std::function<void(ordered_json&)>& change) {
  return [=] {
    ordered_json j = ordered_json::parse(ReadFile(kStudy));
    j["params"] = kParams;
    change(j);
    return j.dump(2);
  };
}

Contents Text(const std::string& text) {
  return [=] { return text; };
}

struct Case {
  std::string name;
  // Files made in the case's folder (the working directory of the run).
  std::vector<std::pair<std::string, Contents>> files;
  std::vector<std::string> args;
  // Substrings of stderr.
  std::vector<std::string> expected;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

const std::string kGoodCsv =
    "t,F1,F2,F3,F4\n0,8e4,8e4,8e4,8e4\n0.01,8e4,8e4,8e4,8e4\n"
    "0.02,8e4,8e4,8e4,8e4\n";

std::vector<std::string> Import(const std::string& forces) {
  return {"import",
          "--forces",
          forces,
          "--params",
          kParams,
          "--rate",
          "100",
          "--x0",
          "0"};
}

std::vector<std::string> Simulate(std::vector<std::string> extra) {
  std::vector<std::string> args = {
      "simulate", "--params", kParams, "--irregularity", kIrregularity};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::vector<Case> Cases() {
  const auto d = [](const std::function<void(ordered_json&)>& change) {
    return std::vector<std::pair<std::string, Contents>>{
        {"d.json", Dataset(change)}};
  };
  const auto good = d([](ordered_json&) {});
  const auto s = [](const std::function<void(ordered_json&)>& change) {
    return std::vector<std::pair<std::string, Contents>>{
        {"s.json", Study(change)}};
  };
  const auto csv = [](const std::string& text) {
    return std::vector<std::pair<std::string, Contents>>{{"f.csv", Text(text)}};
  };
  return {
      // --- Datasets and their force records (fit).
      {"RecordChannelsOfUnequalLength",
       d([](ordered_json& j) {
         Channel(j, 2).erase(Channel(j, 2).size() - 1);
       }),
       {"fit", "d.json"},
       {"d.json: /record/contact_force/2: wheel 3 has 255 samples but wheel 1 "
        "has 256",
        "equal lengths"}},
      {"RecordWithThreeChannels",
       d([](ordered_json& j) { j["record"]["contact_force"].erase(3); }),
       {"fit", "d.json"},
       {"d.json: /record/contact_force: ",
        "expected an array of 4 arrays",
        "in N"}},
      {"RecordWithFiveChannels",
       d([](ordered_json& j) {
         j["record"]["contact_force"].push_back(Channel(j, 0));
       }),
       {"fit", "d.json"},
       {"d.json: /record/contact_force: ", "expected an array of 4 arrays"}},
      {"EmptyRecord",
       d([](ordered_json& j) {
         j["record"]["contact_force"] =
             ordered_json::array({ordered_json::array(),
                                  ordered_json::array(),
                                  ordered_json::array(),
                                  ordered_json::array()});
       }),
       {"fit", "d.json"},
       {"d.json: /record/contact_force/0: wheel 1 has 0 samples",
        "at least 2 contact force samples in N"}},
      {"NullSample",
       d([](ordered_json& j) { Channel(j, 1)[17] = nullptr; }),
       {"fit", "d.json"},
       {"d.json: /record/contact_force/1/17: null is not a valid wheel 2 "
        "contact force at t = 0.0664062 s",
        "expected a finite number in N"}},
      {"NaNLiteralInRecord",
       {{"d.json",
         [] {
           std::string t = DatasetText();
           const std::size_t at = t.find("\"contact_force\": [") + 20;
           return t.insert(t.find(',', at), ",NaN");
         }}},
       {"fit", "d.json"},
       {"d.json: line ", "syntax error", "invalid literal"}},
      {"InfiniteSampleRate",
       {{"d.json",
         [] {
           std::string t = DatasetText();
           const std::size_t at = t.find(':', t.find("\"sample_rate\"")) + 1;
           return t.replace(at, t.find(',', at) - at, "1e999");
         }}},
       {"fit", "d.json"},
       {"d.json: /record/sample_rate: 1e999 is not a valid sample rate",
        "overflows",
        "in Hz"}},
      {"StringSample",
       d([](ordered_json& j) { Channel(j, 0)[3] = "80000"; }),
       {"fit", "d.json"},
       {"/record/contact_force/0/3: the string \"80000\"", "in N"}},
      {"ZeroSampleRate",
       d([](ordered_json& j) { j["record"]["sample_rate"] = 0; }),
       {"fit", "d.json"},
       {"d.json: /record/sample_rate: 0 is not a valid sample rate",
        "positive number in Hz"}},
      {"NegativeSampleRate",
       d([](ordered_json& j) { j["record"]["sample_rate"] = -256; }),
       {"fit", "d.json"},
       {"/record/sample_rate: -256", "positive number in Hz"}},
      {"MissingRecord",
       d([](ordered_json& j) { j.erase("record"); }),
       {"fit", "d.json"},
       {"d.json: /record: missing key \"record\""}},
      {"UnknownDatasetKey",
       d([](ordered_json& j) { j["recrod"] = 1; }),
       {"fit", "d.json"},
       {"d.json: unknown key \"recrod\"", "did you mean \"record\""}},
      {"IrregularityTooShort",
       d([](ordered_json& j) {
         ordered_json& v = j["irregularity"]["values"];
         v.erase(v.begin() + 100, v.end());
       }),
       {"fit", "d.json"},
       {"d.json: /irregularity: the irregularity covers x = [0, 9.66797] m",
        "m short at the end"}},
      {"NegativeMassInsideDataset",
       d([](ordered_json& j) { j["params"]["vehicle"]["m1"] = -1; }),
       {"fit", "d.json"},
       {"d.json: /params/vehicle/m1: -1 is not a valid wheelset 1 mass",
        "positive number in kg"}},
      {"TruncatedDataset",
       // Cut after a comma: a cut inside a number ("121127.") is a syntax
       // error rather than the end of input, and where the 5000th byte falls
       // depends on the length of the source path in the description.
       {{"d.json",
         [] {
           const std::string text = DatasetText();
           return text.substr(0, text.rfind(',', 5000) + 1);
         }}},
       {"fit", "d.json"},
       {"d.json: line ", "unexpected end of input"}},
      {"ParameterFileGivenAsDataset",
       {},
       {"fit", kParams},
       {"/format: missing key \"format\"", "railid-dataset/1"}},
      {"UnknownNameInFitBlock",
       d([](ordered_json& j) {
         j["fit"]["free"] = {"s", "zz"};
       }),
       {"fit", "d.json"},
       {"d.json: /fit/free/1: unknown parameter \"zz\""}},
      {"FitBlockBandAboveNyquist",
       d([](ordered_json& j) {
         j["fit"]["band_hz"] = {2, 300};
       }),
       {"fit", "d.json"},
       {"d.json: /fit/band_hz/1: 300 Hz is above the record's Nyquist "
        "frequency 128 Hz"}},
      // --- fit options.
      {"BandAboveNyquist",
       good,
       {"fit", "d.json", "--band", "2,300"},
       {"--band: the band 2 - 300 Hz reaches above the record's Nyquist "
        "frequency 128 Hz",
        "f_hi <= 128 Hz"}},
      {"BandReversed",
       good,
       {"fit", "d.json", "--band", "50,20"},
       {"--band: expected F_LO,F_HI in Hz with 0 <= F_LO < F_HI"}},
      {"NegativeBand",
       good,
       {"fit", "d.json", "--band", "-1,20"},
       {"--band: ", "0 <= F_LO"}},
      {"BoundsReversed",
       good,
       {"fit", "d.json", "--bounds", "s=9e7:1e7"},
       {"--bounds: bounds [9e+07, 1e+07] N/m^2 of \"s\"",
        "expected lower < upper"}},
      {"StartOutsideBounds",
       good,
       {"fit", "d.json", "--bounds", "s=1e7:5e7", "--start", "s=9e7"},
       {"--bounds: the initial value of \"s\", 9e+07 N/m^2, lies outside its "
        "bounds [1e+07, 5e+07] N/m^2"}},
      {"MalformedBounds",
       good,
       {"fit", "d.json", "--bounds", "s=1e7"},
       {"--bounds: \"s=1e7\": expected NAME=LOWER:UPPER"}},
      {"UnknownFreeName",
       good,
       {"fit", "d.json", "--free", "s,kk"},
       {"--free: \"kk\" is not one of the 43 paper parameters"}},
      {"GeometryFreed",
       good,
       {"fit", "d.json", "--free", "l1"},
       {"--free: \"l1\"", "cannot be freed"}},
      {"UnknownMethod",
       good,
       {"fit", "d.json", "--method", "magic"},
       {"--method"}},
      {"ZeroEvaluations",
       good,
       {"fit", "d.json", "--evaluations", "0"},
       {"--evaluations: expected 1..1e6 evaluations"}},
      {"MissingDatasetFile",
       {},
       {"fit", "nowhere.json"},
       {"nowhere.json: cannot open the file: No such file or directory"}},
      // --- simulate.
      {"ZeroRate",
       {},
       Simulate({"--rate", "0"}),
       {"--rate: ", "expected a sample rate in (0, 1e7] Hz"}},
      {"NegativeDuration",
       {},
       Simulate({"--duration", "-1"}),
       {"--duration: ", "expected a duration > 0 s"}},
      {"NegativeSpeedOption",
       {},
       Simulate({"--v", "-3"}),
       {"--v: -3 is out of range", "m/s"}},
      {"UnknownParameterInSet",
       {},
       Simulate({"--set", "zz=3"}),
       {"--set: \"zz=3\": expected NAME=VALUE"}},
      {"NaNInSet",
       {},
       Simulate({"--set", "s=nan"}),
       {"--set: \"s=nan\": expected a finite number in N/m^2 for s"}},
      {"BadNoise",
       {},
       Simulate({"--noise", "abc"}),
       {"--noise: \"abc\"", "standard deviation in N"}},
      {"FitBandAboveNyquist",
       {},
       Simulate({"--free", "s", "--band", "2,5000"}),
       {"--band: 2,5000 Hz: expected 0 <= F_LO < F_HI <= 1024 Hz"}},
      {"ZeroOversampling",
       {},
       Simulate({"--oversampling", "0"}),
       {"--oversampling: expected 1..16"}},
      {"UnknownEngine",
       {},
       Simulate({"--engine", "magic"}),
       {"--engine: \"magic\"", "\"exact\"", "\"fe\""}},
      {"UnknownKeyInIrregularity",
       {{"i.json", Text(R"({"format": "railid-irregularity/1", "bogus": 1})")}},
       {"simulate", "--params", kParams, "--irregularity", "i.json"},
       {"i.json: unknown key \"bogus\""}},
      {"SupportFileWithoutType",
       {{"f.json",
         Text(R"({"format": "railid-fe-support/1", "segments": []})")}},
       Simulate({"--engine", "fe", "--support-file", "f.json"}),
       {"f.json: /type: missing key \"type\""}},
      // --- import (CSV).
      {"CsvRowWithTooFewFields",
       csv("t,F1,F2,F3,F4\n0,1,2,3,4\n0.01,1,2,3\n"),
       Import("f.csv"),
       {"f.csv: line 3: found 4 columns: expected 5 as in the header on line "
        "1"}},
      {"CsvRowWithTooManyFields",
       csv("t,F1,F2,F3,F4\n0,1,2,3,4,5\n"),
       Import("f.csv"),
       {"f.csv: line 2: found 6 columns: expected 5"}},
      {"EmptyCsv",
       csv(""),
       Import("f.csv"),
       {"f.csv: found no data rows", "in N"}},
      // NaN and empty force cells are missing samples (written null); a
      // missing time stamp and an infinite force are not.
      {"InfInCsv",
       csv("t,F1,F2,F3,F4\n0,1,2,3,4\n0.01,1,inf,3,4\n"),
       Import("f.csv"),
       {"f.csv: line 3, column 3: the text \"inf\" is not a valid wheel 2 "
        "contact force",
        "finite number in N"}},
      {"MissingTimeInCsv",
       csv("t,F1,F2,F3,F4\n0,1,2,3,4\nNaN,1,2,3,4\n"),
       Import("f.csv"),
       {"f.csv: line 3, column 1: the text \"NaN\" (a missing sample) is not a "
        "valid time t",
        "the time column cannot have gaps"}},
      {"CsvNegativeRate",
       csv(kGoodCsv),
       {"import",
        "--forces",
        "f.csv",
        "--params",
        kParams,
        "--rate",
        "-100",
        "--x0",
        "0"},
       {"--rate: -100 is not a valid sample rate", "in Hz"}},
      {"CsvInfiniteX0",
       csv(kGoodCsv),
       {"import",
        "--forces",
        "f.csv",
        "--params",
        kParams,
        "--rate",
        "100",
        "--x0",
        "inf"},
       {"--x0: inf is not a valid carbody-centre position", "in m"}},
      // --- studies (tune, sweep).
      {"UnknownParameterInStudy",
       s([](ordered_json& j) {
         j["variables"]["primary_k"]["set"] = {"k1", "kk2"};
       }),
       {"tune", "s.json"},
       {"s.json: /variables/primary_k/set/1: \"kk2\" is not a known paper "
        "parameter (did you mean \"k2\"?)"}},
      {"StudyBoundsReversed",
       s([](ordered_json& j) {
         j["variables"]["primary_k"]["bounds"] = {8e4, 2e3};
       }),
       {"tune", "s.json"},
       {"s.json: /variables/primary_k/bounds: lower 80000 is not below upper "
        "2000 N s/m"}},
      {"StudyStartOutsideBounds",
       s([](ordered_json& j) { j["variables"]["primary_k"]["start"] = 1e6; }),
       {"tune", "s.json"},
       {"s.json: /variables/primary_k/start", "1e+06"}},
      {"UnknownQuantity",
       s([](ordered_json& j) { j["objective"]["maximize"] = "happiness"; }),
       {"tune", "s.json"},
       {"s.json: /objective/maximize: \"happiness\" is not a known quantity"}},
      {"NegativeStudySpeed",
       s([](ordered_json& j) {
         j["speeds"] = {30, -50};
       }),
       {"tune", "s.json"},
       {"s.json: /speeds/1: -50 is not a valid speed", "in m/s"}},
      {"StudyParamsFileMissing",
       s([](ordered_json& j) { j["params"] = "nowhere.json"; }),
       {"tune", "s.json"},
       {"s.json: /params: the string \"nowhere.json\": cannot open the "
        "parameter file"}},
      {"SweepUnknownVariable",
       s([](ordered_json&) {}),
       {"sweep", "s.json", "--grid", "tertiary_k=3"},
       {"--grid: \"tertiary_k\" is not a variable of the study"}},
      {"SweepZeroThreads",
       s([](ordered_json&) {}),
       {"sweep", "s.json", "--grid", "primary_k=3", "-j", "0"},
       {"-j: 0: expected 1..256 threads"}},
      {"SweepOnePoint",
       s([](ordered_json&) {}),
       {"sweep", "s.json", "--grid", "primary_k=1"},
       {"--grid: primary_k=1: expected 2..10000 points"}},
      // --- frf, free, modes, stability.
      {"NegativeFrequency",
       {},
       {"frf", "--params", kParams, "--freq", "-3"},
       {"--freq: -3 is out of range", "(0, 1e6) Hz"}},
      {"NaNFrequency",
       {},
       {"frf", "--params", kParams, "--freq", "nan"},
       {"--freq: nan is out of range"}},
      {"ZeroGridPoints",
       {},
       {"frf", "--params", kParams, "--fmin", "1", "--fmax", "10", "--n", "0"},
       {"--n: 0: expected 1..1e6 points"}},
      {"UnknownInitialDof",
       {{"n.json",
         Text(R"({"format": "railid-initial/1", "displacement": {"zz": 1}})")}},
       {"free",
        "--params",
        kParams,
        "--initial",
        "n.json",
        "--duration",
        "1",
        "--rate",
        "100"},
       {"n.json: /displacement: unknown key \"zz\"", "Z1"}},
      {"NaNFmax",
       {},
       {"modes", "--params", kParams, "--fmax", "nan"},
       {"--fmax: nan is out of range", "Hz"}},
      {"ZeroSteps",
       {},
       {"stability",
        "--params",
        kParams,
        "--vmin",
        "1",
        "--vmax",
        "10",
        "--steps",
        "0"},
       {"--steps: 0: expected 2..10000 speeds"}},
  };
}

std::map<std::string, std::string> Snapshot(const TempDir& dir) {
  std::map<std::string, std::string> files;
  for (const std::string& name : dir.Listing())
    files[name] = ReadFile(dir.Path(name));
  return files;
}

class MalformedInput : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedInput, ExitsTwoWithOneMessageAndTouchesNothing) {
  const Case& c = GetParam();
  const TempDir dir("railid_malformed");
  for (const auto& [name, contents] : c.files) dir.File(name, contents());
  const std::map<std::string, std::string> before = Snapshot(dir);
  for (const bool with_out : {false, true}) {
    SCOPED_TRACE(with_out ? "with --out" : "to stdout");
    std::vector<std::string> args = c.args;
    if (with_out) args.insert(args.begin() + 1, {"--out", "out.json"});
    const RunResult r = RunIdentify(args, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    // The error is the first thing on stderr: nothing ran before it.
    EXPECT_THAT(r.err, StartsWith("identify: error: "));
    for (const std::string& expected : c.expected)
      EXPECT_THAT(r.err, HasSubstr(expected));
    EXPECT_EQ(Snapshot(dir), before) << "an input changed or a file appeared";
  }
}

INSTANTIATE_TEST_SUITE_P(AllCommands,
                         MalformedInput,
                         ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

// --out naming one of the command's own inputs is refused before any work,
// and the input stays as it was.
TEST(OutFile, NeverOverwritesAnInput) {
  const TempDir dir("railid_malformed");
  const std::string params = dir.File("p.json", ReadFile(kParams));
  const std::string irregularity = dir.File("i.json", ReadFile(kIrregularity));
  const std::string dataset = dir.File("d.json", DatasetText());
  const std::string study = dir.File(
      "s.json", Study([&](ordered_json& j) { j["params"] = "p.json"; })());
  const std::string forces = dir.File("f.csv", kGoodCsv);
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs = {
      {dataset, {"fit", dataset}},
      {params,
       {"simulate", "--params", params, "--irregularity", irregularity}},
      {irregularity,
       {"simulate", "--params", params, "--irregularity", irregularity}},
      {study, {"tune", study}},
      {study, {"sweep", study, "--grid", "primary_k=2"}},
      {params, {"modes", "--params", params}},
      {params, {"frf", "--params", params, "--freq", "3"}},
      {forces, Import(forces)},
  };
  const std::map<std::string, std::string> before = Snapshot(dir);
  for (const auto& [input, args] : runs) {
    SCOPED_TRACE(args[0] + " --out " + input);
    std::vector<std::string> with_out = args;
    with_out.insert(with_out.begin() + 1, {"--out", input});
    const RunResult r = RunIdentify(with_out, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, StartsWith("identify: error: "));
    EXPECT_THAT(r.err, HasSubstr("--out: refusing to overwrite input file"));
    EXPECT_EQ(Snapshot(dir), before);
  }
}

TEST(MalformedInputTable, HasAtLeastFortyCasesOverEveryCommand) {
  const std::vector<Case> cases = Cases();
  EXPECT_GE(cases.size(), 40u);
  std::map<std::string, int> per_command;
  for (const Case& c : cases) ++per_command[c.args.at(0)];
  for (const char* command : {"fit",
                              "simulate",
                              "import",
                              "tune",
                              "sweep",
                              "frf",
                              "free",
                              "modes",
                              "stability"})
    EXPECT_GT(per_command[command], 0) << command;
}

}  // namespace malformed_input_test
