// SPDX-License-Identifier: MIT
// Irregularity input files (io/irregularity_json.h, docs/irregularity.md):
// both forms read back what was written, defaults, relative profile files,
// and every rejection names the file, the JSON pointer (or CSV line and
// column), the value and what was expected with its unit.
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include "railid/io/irregularity_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "railid/core/error.h"
#include "railid/io/json_input.h"
#include "testing/test_util.h"

namespace railid {
namespace irregularity_json_test {

using nlohmann::json;
using ::testing::HasSubstr;

IrregularityInput FromText(const std::string& text,
                           const std::string& file = "irr.json") {
  return IrregularityFromJson(ParseJsonText(text, file), file);
}

InputError ErrorOf(const std::string& text) {
  return testing::CatchInputError([&] { FromText(text); });
}

// One component in a generator spec.
InputError ComponentError(const std::string& component) {
  return ErrorOf(R"({"components": [)" + component + "]}");
}

// A test-local writer of the generator form (the library has none), used to
// check that what the reader returns writes back to the same document.
json SpecToJson(const IrregularitySpec& spec) {
  json components = json::array();
  for (const IrregularityComponent& component : spec.components) {
    json c;
    if (const auto* s = std::get_if<SpectrumComponent>(&component)) {
      c["spectrum"] = ToString(s->spectrum);
      c["wavelength_m"] = {s->wavelength_min, s->wavelength_max};
      c["scale"] = s->scale;
      c["harmonics"] = s->harmonics;
    } else if (const auto* h = std::get_if<HarmonicComponent>(&component)) {
      c["harmonic"] = {{"amplitude_m", h->amplitude},
                       {"wavelength_m", h->wavelength},
                       {"phase_rad", h->phase}};
    } else if (const auto* d = std::get_if<DipComponent>(&component)) {
      c["dip"] = {
          {"x_m", d->x_center}, {"depth_m", d->depth}, {"length_m", d->length}};
    } else if (const auto* j = std::get_if<JointsComponent>(&component)) {
      c["joints"] = {{"x_first_m", j->x_first},
                     {"spacing_m", j->spacing},
                     {"depth_m", j->depth},
                     {"length_m", j->length}};
    } else {
      c["profile_file"] = std::get<ProfileComponent>(component).file;
    }
    components.push_back(c);
  }
  return json{{"components", components}, {"seed", spec.seed}};
}

const char kCsv[] =
    "x_m,r_m\n"
    "# measured with a trolley\n"
    "0, 0\n"
    "\n"
    "1.5,1e-3  # comment after a row\n"
    "3.0,-2.5e-4\r\n";

const char kFullSpec[] = R"({
  "seed": 12345,
  "components": [
    {"spectrum": "german_low", "wavelength_m": [1, 50], "scale": 2.5,
     "harmonics": 300},
    {"spectrum": "rail_roughness"},
    {"harmonic": {"amplitude_m": 1e-3, "wavelength_m": 2, "phase_rad": 0.25}},
    {"harmonic": {"amplitude_m": -2e-4, "wavelength_m": 0.7}},
    {"dip": {"x_m": 40, "depth_m": 2e-3, "length_m": 1}},
    {"joints": {"x_first_m": -3, "spacing_m": 25, "depth_m": 1e-3,
                "length_m": 0.5}},
    {"profile_file": "measured.csv"}
  ]})";

void ExpectFullSpec(const IrregularitySpec& spec, const std::string& csv_path) {
  EXPECT_EQ(spec.seed, 12345u);
  ASSERT_EQ(spec.components.size(), 7u);
  const auto& s0 = std::get<SpectrumComponent>(spec.components[0]);
  EXPECT_EQ(s0.spectrum, IrregularitySpectrum::kGermanLow);
  EXPECT_EQ(s0.wavelength_min, 1.0);
  EXPECT_EQ(s0.wavelength_max, 50.0);
  EXPECT_EQ(s0.scale, 2.5);
  EXPECT_EQ(s0.harmonics, 300);
  const auto& s1 = std::get<SpectrumComponent>(spec.components[1]);
  EXPECT_EQ(s1.spectrum, IrregularitySpectrum::kRailRoughness);
  EXPECT_EQ(s1.wavelength_min, 0.003);  // default band
  EXPECT_EQ(s1.wavelength_max, 0.5);
  EXPECT_EQ(s1.scale, 1.0);
  EXPECT_EQ(s1.harmonics, 2000);
  const auto& h0 = std::get<HarmonicComponent>(spec.components[2]);
  EXPECT_EQ(h0.amplitude, 1e-3);
  EXPECT_EQ(h0.wavelength, 2.0);
  EXPECT_EQ(h0.phase, 0.25);
  const auto& h1 = std::get<HarmonicComponent>(spec.components[3]);
  EXPECT_EQ(h1.amplitude, -2e-4);
  EXPECT_EQ(h1.wavelength, 0.7);
  EXPECT_EQ(h1.phase, 0.0);
  const auto& d = std::get<DipComponent>(spec.components[4]);
  EXPECT_EQ(d.x_center, 40.0);
  EXPECT_EQ(d.depth, 2e-3);
  EXPECT_EQ(d.length, 1.0);
  const auto& j = std::get<JointsComponent>(spec.components[5]);
  EXPECT_EQ(j.x_first, -3.0);
  EXPECT_EQ(j.spacing, 25.0);
  EXPECT_EQ(j.depth, 1e-3);
  EXPECT_EQ(j.length, 0.5);
  const auto& p = std::get<ProfileComponent>(spec.components[6]);
  EXPECT_EQ(p.file, csv_path);
  EXPECT_EQ(p.x, (std::vector<double>{0.0, 1.5, 3.0}));
  EXPECT_EQ(p.r, (std::vector<double>{0.0, 1e-3, -2.5e-4}));
}

// ----------------------------------------------------------------------------
// Both forms.

TEST(IrregularityJson, SampledProfileRoundTripsBitForBit) {
  SampledProfile profile;
  profile.x_start = -200.125;
  profile.dx = 0.005;
  profile.values = {
      0.1, 1.0 / 3.0, -2.5e-7, 0.0, 1e-300, 4.9406564584124654e-324};
  const std::string text = SampledProfileToJson(profile).dump();
  const IrregularityInput input = FromText(text);
  ASSERT_TRUE(std::holds_alternative<SampledProfile>(input));
  const auto& back = std::get<SampledProfile>(input);
  EXPECT_EQ(back.x_start, profile.x_start);
  EXPECT_EQ(back.dx, profile.dx);
  EXPECT_EQ(back.values, profile.values);

  const testing::TempDir dir("irregularity_json");
  const std::string path = dir.File("sampled.json", text);
  const IrregularityInput from_file = LoadIrregularityFile(path);
  const auto& loaded = std::get<SampledProfile>(from_file);
  EXPECT_EQ(loaded.values, profile.values);
}

TEST(IrregularityJson, GeneratorSpecReadsEveryKindAndWritesBack) {
  const testing::TempDir dir("irregularity_json");
  const std::string csv = dir.File("measured.csv", kCsv);
  const std::string path = dir.File("spec.json", kFullSpec);
  const IrregularityInput input = LoadIrregularityFile(path);
  ASSERT_TRUE(std::holds_alternative<IrregularitySpec>(input));
  const auto& spec = std::get<IrregularitySpec>(input);
  ExpectFullSpec(spec, csv);

  // Written back (absolute profile path) and read again: the same spec.
  const std::string again = dir.File("again.json", SpecToJson(spec).dump(2));
  ExpectFullSpec(std::get<IrregularitySpec>(LoadIrregularityFile(again)), csv);
}

TEST(IrregularityJson, DefaultsSeedAndBands) {
  const auto spec = std::get<IrregularitySpec>(FromText(
      R"({"components": [{"spectrum": "fra_6"}, {"spectrum": "german_high"}]})"));
  EXPECT_EQ(spec.seed, 1u);
  const auto& fra = std::get<SpectrumComponent>(spec.components[0]);
  EXPECT_EQ(fra.wavelength_min, 1.524);
  EXPECT_EQ(fra.wavelength_max, 304.8);
  const auto& german = std::get<SpectrumComponent>(spec.components[1]);
  EXPECT_EQ(german.wavelength_min, 0.5);
  EXPECT_EQ(german.wavelength_max, 80.0);
  // Largest seed, and an integral double.
  EXPECT_EQ(std::get<IrregularitySpec>(
                FromText(R"({"components": [{"spectrum": "fra_1"}],
                             "seed": 9007199254740991})"))
                .seed,
            9007199254740991u);
  EXPECT_EQ(std::get<IrregularitySpec>(
                FromText(R"({"components": [{"spectrum": "fra_1"}],
                             "seed": 7.0})"))
                .seed,
            7u);
}

TEST(IrregularityJson, ProfileFileIsRelativeToTheJsonFolder) {
  const testing::TempDir dir("irregularity_json");
  std::filesystem::create_directories(dir.Path("a/b"));
  const std::string csv = dir.File("a/b/p.csv", "0,1e-3\n10,2e-3\n");
  const std::string path = dir.File(
      "a/spec.json", R"({"components": [{"profile_file": "b/p.csv"}]})");
  const auto spec = std::get<IrregularitySpec>(LoadIrregularityFile(path));
  const auto& p = std::get<ProfileComponent>(spec.components[0]);
  EXPECT_EQ(p.file, csv);
  EXPECT_EQ(p.r, (std::vector<double>{1e-3, 2e-3}));
}

// ----------------------------------------------------------------------------
// Errors of the JSON document.

TEST(IrregularityJson, UnknownKeysGetDidYouMean) {
  InputError e = ErrorOf(R"({"component": [{"spectrum": "fra_1"}]})");
  EXPECT_EQ(e.file(), "irr.json");
  EXPECT_EQ(e.where(), "");
  EXPECT_THAT(e.what(), HasSubstr("did you mean \"components\""));
  e = ErrorOf(R"({"components": [{"spectrum": "fra_1"}], "sed": 2})");
  EXPECT_THAT(e.what(), HasSubstr("did you mean \"seed\""));
  e = ComponentError(R"({"spectrum": "fra_1", "wavelength": [2, 40]})");
  EXPECT_EQ(e.where(), "/components/0");
  EXPECT_THAT(e.what(), HasSubstr("did you mean \"wavelength_m\""));
  e = ComponentError(R"({"spectrun": "fra_1"})");
  EXPECT_EQ(e.where(), "/components/0");
  EXPECT_THAT(e.what(), HasSubstr("did you mean \"spectrum\""));
  e = ComponentError(R"({"dip": {"x_m": 1, "depth_m": 1e-3, "lenght_m": 1}})");
  EXPECT_EQ(e.where(), "/components/0/dip");
  EXPECT_THAT(e.what(), HasSubstr("did you mean \"length_m\""));
  e = ComponentError(
      R"({"harmonic": {"amplitude_m": 1e-3, "wavelength_m": 2}, "scale": 2})");
  EXPECT_EQ(e.where(), "/components/0");
  EXPECT_THAT(e.what(), HasSubstr("\"scale\""));
}

TEST(IrregularityJson, UnknownSpectrum) {
  InputError e = ComponentError(R"({"spectrum": "german_lwo"})");
  EXPECT_EQ(e.where(), "/components/0/spectrum");
  EXPECT_THAT(e.what(), HasSubstr("\"german_lwo\""));
  EXPECT_THAT(e.what(), HasSubstr("did you mean \"german_low\""));
  EXPECT_THAT(e.what(), HasSubstr("rail_roughness"));
  e = ComponentError(R"({"spectrum": "ballast"})");
  EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("did you mean")));
  EXPECT_THAT(e.what(), HasSubstr("expected one of german_low, german_high"));
  e = ComponentError(R"({"spectrum": 3})");
  EXPECT_EQ(e.where(), "/components/0/spectrum");
}

TEST(IrregularityJson, BadBands) {
  InputError e =
      ComponentError(R"({"spectrum": "fra_2", "wavelength_m": [80, 0.5]})");
  EXPECT_EQ(e.where(), "/components/0/wavelength_m");
  EXPECT_THAT(e.what(), HasSubstr("[80,0.5]"));
  EXPECT_THAT(e.what(), HasSubstr("shortest < longest, in m"));
  e = ComponentError(R"({"spectrum": "fra_2", "wavelength_m": [0, 50]})");
  EXPECT_EQ(e.where(), "/components/0/wavelength_m/0");
  EXPECT_THAT(e.what(), HasSubstr("positive number in m"));
  e = ComponentError(R"({"spectrum": "fra_2", "wavelength_m": [1, 2, 3]})");
  EXPECT_EQ(e.where(), "/components/0/wavelength_m");
  e = ComponentError(R"({"spectrum": "fra_2", "wavelength_m": 5})");
  EXPECT_EQ(e.where(), "/components/0/wavelength_m");
  EXPECT_THAT(e.what(), HasSubstr("[shortest, longest]"));
}

TEST(IrregularityJson, BadNumbersNameValueAndUnit) {
  InputError e =
      ComponentError(R"({"dip": {"x_m": 1, "depth_m": 1e-3, "length_m": -1}})");
  EXPECT_EQ(e.where(), "/components/0/dip/length_m");
  EXPECT_THAT(e.what(), HasSubstr("-1"));
  EXPECT_THAT(e.what(), HasSubstr("a positive number in m"));
  e = ComponentError(
      R"({"harmonic": {"amplitude_m": "1mm", "wavelength_m": 2}})");
  EXPECT_EQ(e.where(), "/components/0/harmonic/amplitude_m");
  EXPECT_THAT(e.what(), HasSubstr("in m"));
  e = ComponentError(
      R"({"harmonic": {"amplitude_m": 1e-3, "wavelength_m": 0}})");
  EXPECT_EQ(e.where(), "/components/0/harmonic/wavelength_m");
  e = ComponentError(R"({"harmonic": {"wavelength_m": 2}})");
  EXPECT_EQ(e.where(), "/components/0/harmonic/amplitude_m");
  EXPECT_THAT(e.what(), HasSubstr("missing key \"amplitude_m\""));
  e = ComponentError(R"({"joints": {"x_first_m": 0, "spacing_m": 0.5,
                                    "depth_m": 1e-3, "length_m": 0.5}})");
  EXPECT_EQ(e.where(), "/components/0/joints/spacing_m");
  EXPECT_THAT(e.what(), HasSubstr("0.5"));
  EXPECT_THAT(e.what(), HasSubstr("greater than the dip length"));
  e = ComponentError(R"({"spectrum": "fra_2", "scale": 0})");
  EXPECT_EQ(e.where(), "/components/0/scale");
  EXPECT_THAT(e.what(), HasSubstr("positive number (dimensionless)"));
  for (const char* bad : {"0", "100001", "2.5", "\"many\""}) {
    e = ComponentError(std::string(R"({"spectrum": "fra_2", "harmonics": )") +
                       bad + "}");
    EXPECT_EQ(e.where(), "/components/0/harmonics") << bad;
    EXPECT_THAT(e.what(), HasSubstr("from 1 to 100000")) << bad;
  }
  for (const char* bad : {"-1", "1.5", "9007199254740992", "\"one\"", "null"}) {
    e = ErrorOf(
        std::string(R"({"components": [{"spectrum": "fra_2"}], "seed": )") +
        bad + "}");
    EXPECT_EQ(e.where(), "/seed") << bad;
    EXPECT_THAT(e.what(), HasSubstr("non-negative integer below 2^53")) << bad;
  }
}

TEST(IrregularityJson, BadStructure) {
  InputError e = ErrorOf(R"({"components": []})");
  EXPECT_EQ(e.where(), "/components");
  EXPECT_THAT(e.what(), HasSubstr("non-empty array"));
  e = ErrorOf(R"({"components": {"spectrum": "fra_1"}})");
  EXPECT_EQ(e.where(), "/components");
  e = ErrorOf(R"({"seed": 3})");
  EXPECT_EQ(e.where(), "/components");
  EXPECT_THAT(e.what(), HasSubstr("missing key \"components\""));
  e = ErrorOf("[1, 2]");
  EXPECT_EQ(e.where(), "");
  EXPECT_THAT(e.what(), HasSubstr("an array"));
  e = ComponentError("3");
  EXPECT_EQ(e.where(), "/components/0");
  EXPECT_THAT(e.what(), HasSubstr("expected a JSON object"));
  e = ComponentError("{}");
  EXPECT_EQ(e.where(), "/components/0");
  EXPECT_THAT(e.what(), HasSubstr("\"profile_file\""));
  e = ComponentError(
      R"({"spectrum": "fra_1", "dip": {"x_m": 0, "depth_m": 0, "length_m": 1}})");
  EXPECT_EQ(e.where(), "/components/0");
  EXPECT_THAT(e.what(), HasSubstr("exactly one"));
  e = ErrorOf(R"({"components": [{"spectrum": "fra_1"}, {"harmonic": 2}]})");
  EXPECT_EQ(e.where(), "/components/1/harmonic");
  // A sampled block is recognised by x_start, dx or values.
  e = ErrorOf(R"({"x_start": 0, "dx": 0.1, "values": [1]})");
  EXPECT_EQ(e.where(), "/values");
  e = ErrorOf(R"({"dx": 0.1, "values": [1, 2]})");
  EXPECT_THAT(e.what(), HasSubstr("x_start"));
}

TEST(IrregularityJson, FileErrors) {
  const testing::TempDir dir("irregularity_json");
  const std::string missing = dir.Path("nope.json");
  InputError e =
      testing::CatchInputError([&] { LoadIrregularityFile(missing); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_THAT(e.what(), HasSubstr("cannot open"));

  const std::string spec = dir.File(
      "spec.json", R"({"components": [{"profile_file": "gone.csv"}]})");
  e = testing::CatchInputError([&] { LoadIrregularityFile(spec); });
  EXPECT_EQ(e.file(), spec);
  EXPECT_EQ(e.where(), "/components/0/profile_file");
  EXPECT_THAT(e.what(), HasSubstr(dir.Path("gone.csv")));
  EXPECT_THAT(e.what(), HasSubstr("cannot open"));

  const std::string empty_name =
      dir.File("empty.json", R"({"components": [{"profile_file": ""}]})");
  e = testing::CatchInputError([&] { LoadIrregularityFile(empty_name); });
  EXPECT_EQ(e.where(), "/components/0/profile_file");

  // Overflowing numbers are reported with the field's meaning and unit.
  const std::string overflow = dir.File(
      "overflow.json",
      R"({"components": [{"harmonic": {"amplitude_m": 1e999, "wavelength_m": 1}}]})");
  e = testing::CatchInputError([&] { LoadIrregularityFile(overflow); });
  EXPECT_EQ(e.where(), "/components/0/harmonic/amplitude_m");
  EXPECT_THAT(e.what(), HasSubstr("harmonic amplitude"));
  EXPECT_THAT(e.what(), HasSubstr("in m"));

  // An error inside the CSV names the CSV.
  dir.File("bad.csv", "0,0\n1,x\n");
  const std::string uses_bad = dir.File(
      "uses_bad.json", R"({"components": [{"profile_file": "bad.csv"}]})");
  e = testing::CatchInputError([&] { LoadIrregularityFile(uses_bad); });
  EXPECT_EQ(e.file(), dir.Path("bad.csv"));
  EXPECT_EQ(e.where(), "line 2, column 2");
}

// ----------------------------------------------------------------------------
// CSV profiles.

TEST(ProfileCsv, ReadsHeaderCommentsBlankLinesAndCrlf) {
  const testing::TempDir dir("profile_csv");
  const std::string path = dir.File("p.csv", kCsv);
  const ProfileComponent p = LoadProfileCsv(path);
  EXPECT_EQ(p.file, path);
  EXPECT_EQ(p.x, (std::vector<double>{0.0, 1.5, 3.0}));
  EXPECT_EQ(p.r, (std::vector<double>{0.0, 1e-3, -2.5e-4}));
  // No header, a leading '+', a byte-order mark.
  const ProfileComponent q =
      LoadProfileCsv(dir.File("q.csv", "\xEF\xBB\xBF-1,+2e-3\n2,0.5e-3\n"));
  EXPECT_EQ(q.x, (std::vector<double>{-1.0, 2.0}));
  EXPECT_EQ(q.r, (std::vector<double>{2e-3, 0.5e-3}));
}

TEST(ProfileCsv, ErrorsNameLineColumnAndValue) {
  const testing::TempDir dir("profile_csv");
  auto error = [&](const std::string& contents) {
    const std::string path = dir.File("e.csv", contents);
    InputError e = testing::CatchInputError([&] { LoadProfileCsv(path); });
    EXPECT_EQ(e.file(), path);
    return e;
  };
  InputError e = error("x,r\n0,0\n1,abc\n");
  EXPECT_EQ(e.where(), "line 3, column 2");
  EXPECT_THAT(e.what(), HasSubstr("\"abc\""));
  EXPECT_THAT(e.what(),
              HasSubstr("irregularity r: expected a finite number in m"));
  e = error("0,0\n# c\n1.5e,0\n");
  EXPECT_EQ(e.where(), "line 3, column 1");
  EXPECT_THAT(e.what(), HasSubstr("position x"));
  e = error("0,0\n1\n");
  EXPECT_EQ(e.where(), "line 2");
  EXPECT_THAT(e.what(), HasSubstr("found 1 column: expected 2"));
  e = error("0,0\n1,2,3\n");
  EXPECT_EQ(e.where(), "line 2");
  EXPECT_THAT(e.what(), HasSubstr("found 3 columns"));
  e = error("0,0\n1,\n");
  EXPECT_EQ(e.where(), "line 2, column 2");
  EXPECT_THAT(e.what(), HasSubstr("an empty field"));
  e = error("0,0\n\n2,1\n2,3\n");
  EXPECT_EQ(e.where(), "line 4, column 1");
  EXPECT_THAT(e.what(),
              HasSubstr("x = 2 m is not greater than x = 2 m on line 3"));
  e = error("0,0\n-1,3\n");
  EXPECT_EQ(e.where(), "line 2, column 1");
  e = error("0,0\n1,inf\n");
  EXPECT_EQ(e.where(), "line 2, column 2");
  EXPECT_THAT(e.what(), HasSubstr("finite"));
  e = error("0,0\n1,nan\n");
  EXPECT_EQ(e.where(), "line 2, column 2");
  e = error("0,0\n1e999,0\n");
  EXPECT_EQ(e.where(), "line 2, column 1");
  EXPECT_THAT(e.what(), HasSubstr("1e999"));
  e = error("x,r\n0,0\n");
  EXPECT_EQ(e.where(), "");
  EXPECT_THAT(e.what(), HasSubstr("found 1 data row: expected at least 2"));
  e = error("# only a comment\n\n");
  EXPECT_THAT(e.what(), HasSubstr("found 0 data rows"));
  e = error("x,r\nx,r\n");  // only the first line may be a header
  EXPECT_EQ(e.where(), "line 2, column 1");

  const std::string missing = dir.Path("missing.csv");
  e = testing::CatchInputError([&] { LoadProfileCsv(missing); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_THAT(e.what(), HasSubstr("cannot open the file"));
}

}  // namespace irregularity_json_test
}  // namespace railid
