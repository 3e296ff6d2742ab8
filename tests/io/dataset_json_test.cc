// SPDX-License-Identifier: MIT
// Dataset files (railid-dataset/1): exact round trip, optional blocks and
// every class of bad input rejected at the right JSON pointer with the value
// and the unit. The coverage rule: coverage_test.cc.

// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build many json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include "railid/io/dataset_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "io/dataset_fixtures.h"
#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/io/json_input.h"
#include "railid/io/params_json.h"
#include "testing/test_util.h"

namespace railid {
namespace dataset_json_test {

using nlohmann::json;
using ::railid::testing::AsInput;
using ::railid::testing::CatchInputError;
using ::railid::testing::FullDataset;
using ::railid::testing::kManchester;
using ::railid::testing::kSampleRate;
using ::railid::testing::kSamples;
using ::railid::testing::kX0;
using ::railid::testing::MinimalDataset;
using ::railid::testing::Number;
using ::railid::testing::Profile;
using ::railid::testing::TempDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

// The InputError of FullDataset() with `pointer` set to `value`.
InputError ErrorWith(const std::string& pointer, const json& value) {
  json j = AsInput(FullDataset());
  j[json::json_pointer(pointer)] = value;
  return CatchInputError([&] { DatasetFromJson(j, "bad.json"); });
}

// ... with the member at `pointer` removed.
InputError ErrorWithout(const std::string& pointer) {
  json j = AsInput(FullDataset());
  const json::json_pointer p(pointer);
  j[p.parent_pointer()].erase(p.back());
  return CatchInputError([&] { DatasetFromJson(j, "bad.json"); });
}

void ExpectSameDataset(const Dataset& a, const Dataset& b) {
  EXPECT_EQ(a.description, b.description);
  Parameters<double> pb = b.params;
  ForEachParameter(a.params, [&](int i, const double& x) {
    EXPECT_EQ(x, ParameterByIndex(pb, i)) << ParameterTable()[i].name;
  });
  EXPECT_EQ(a.params.g, b.params.g);
  EXPECT_EQ(a.record.sample_rate, b.record.sample_rate);
  EXPECT_EQ(a.record.x0, b.record.x0);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a.record.contact_force[i], b.record.contact_force[i]) << i;
  }
  ASSERT_EQ(a.irregularity.has_value(), b.irregularity.has_value());
  if (a.irregularity) {
    EXPECT_EQ(a.irregularity->x_start, b.irregularity->x_start);
    EXPECT_EQ(a.irregularity->dx, b.irregularity->dx);
    EXPECT_EQ(a.irregularity->values, b.irregularity->values);
  }
  EXPECT_EQ(a.truth, b.truth);
  ASSERT_EQ(a.fit.has_value(), b.fit.has_value());
  if (a.fit) {
    EXPECT_EQ(a.fit->free, b.fit->free);
    EXPECT_EQ(a.fit->bounds, b.fit->bounds);
    EXPECT_EQ(a.fit->band_hz, b.fit->band_hz);
  }
  ASSERT_EQ(a.generator.has_value(), b.generator.has_value());
  if (a.generator) {
    EXPECT_EQ(a.generator->program, b.generator->program);
    EXPECT_EQ(a.generator->engine, b.generator->engine);
    EXPECT_EQ(a.generator->noise_sigma, b.generator->noise_sigma);
    EXPECT_EQ(a.generator->noise_seed, b.generator->noise_seed);
    EXPECT_EQ(a.generator->irregularity_seed, b.generator->irregularity_seed);
    EXPECT_EQ(a.generator->zero_filled_m, b.generator->zero_filled_m);
    ASSERT_EQ(a.generator->tensile_contact.has_value(),
              b.generator->tensile_contact.has_value());
    if (a.generator->tensile_contact) {
      EXPECT_EQ(a.generator->tensile_contact->force,
                b.generator->tensile_contact->force);
      EXPECT_EQ(a.generator->tensile_contact->wheel,
                b.generator->tensile_contact->wheel);
      EXPECT_EQ(a.generator->tensile_contact->t,
                b.generator->tensile_contact->t);
    }
  }
}

TEST(DatasetToJson, RoundTripsExactlyThroughText) {
  Dataset d = FullDataset();
  // Values without a short decimal form.
  d.record.sample_rate = 1e3 / 3.0;
  d.record.x0 = 0.1 + 0.2;
  d.record.contact_force[2][7] = std::nextafter(1e5, 2e5);
  d.record.contact_force[3][0] = -5e-324;
  d.irregularity->x_start = -20.0 / 3.0 - 5.0;
  d.irregularity->dx = 0.1 + 0.15;
  d.irregularity->values[3] = 1.0 / 3.0 * 1e-3;
  d.truth[0].second = 0.1 * 3e8;  // "s" (paper order: s, k, sH)
  d.fit->band_hz = std::array<double, 2>{0.0, 1.0 / 7.0 * 1e3};
  const std::string text = DatasetToJson(d).dump();
  const Dataset back = DatasetFromJson(ParseJsonText(text, "d.json"), "d.json");
  EXPECT_EQ(back.file, "d.json");
  ExpectSameDataset(d, back);
  // And byte for byte on rewriting.
  EXPECT_EQ(DatasetToJson(back).dump(), text);
}

TEST(DatasetToJson, DocumentedKeyOrderAndOmittedBlocks) {
  std::vector<std::string> keys;
  const nlohmann::ordered_json full = DatasetToJson(FullDataset());
  for (const auto& item : full.items()) {
    keys.push_back(item.key());
  }
  EXPECT_EQ(keys,
            (std::vector<std::string>{"format",
                                      "description",
                                      "params",
                                      "record",
                                      "irregularity",
                                      "truth",
                                      "fit",
                                      "generator"}));
  keys.clear();
  const nlohmann::ordered_json minimal = DatasetToJson(MinimalDataset());
  for (const auto& item : minimal.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"format", "params", "record"}));
  keys.clear();
  for (const auto& item : minimal["record"].items()) keys.push_back(item.key());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"sample_rate", "x0", "contact_force"}));
  EXPECT_EQ(minimal["format"], "railid-dataset/1");
}

TEST(DatasetToJson, NamedBlocksInPaperOrder) {
  Dataset d = FullDataset();
  d.truth = {{"sH", 2.22e9}, {"s", 9.4e7}};
  const nlohmann::ordered_json out = DatasetToJson(d);
  EXPECT_EQ(out["truth"].begin().key(), "s");
  const Dataset back = DatasetFromJson(AsInput(d), "d.json");
  EXPECT_EQ(back.truth,
            (std::vector<std::pair<std::string, double>>{{"s", 9.4e7},
                                                         {"sH", 2.22e9}}));
  EXPECT_EQ(back.fit->free, (std::vector<std::string>{"sH", "s", "k"}));
}

TEST(DatasetToJson, InvalidDatasetIsAnInternalError) {
  Dataset d = MinimalDataset();
  d.record.contact_force[1].pop_back();
  EXPECT_THROW(DatasetToJson(d), InternalError);
  d = MinimalDataset();
  d.record.contact_force[0][3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(DatasetToJson(d), InternalError);
  d = FullDataset();
  d.truth.emplace_back("bogus", 1.0);
  EXPECT_THROW(DatasetToJson(d), InternalError);
}

TEST(DatasetToJson, MissingSampleIsWrittenNullAndReadBackByProfileOnly) {
  Dataset d = MinimalDataset();
  d.record.contact_force[2][1] = std::nan("");
  const std::string text = DatasetToJson(d).dump();
  const std::string channel =
      DatasetToJson(d)["record"]["contact_force"][2].dump();
  EXPECT_THAT(channel, ::testing::HasSubstr(",null,"));
  DatasetLoadOptions profile;
  profile.allow_missing_samples = true;
  const Dataset back = DatasetFromText(text, "d.json", profile);
  EXPECT_TRUE(std::isnan(back.record.contact_force[2][1]));
  EXPECT_EQ(back.record.contact_force[2][0], d.record.contact_force[2][0]);
  EXPECT_THROW(DatasetFromText(text, "d.json"), InputError);
}

TEST(LoadDatasetFile, MinimalDatasetWithoutOptionalBlocksLoads) {
  const TempDir dir("railid_dataset");
  const std::string path =
      dir.File("minimal.json", DatasetToJson(MinimalDataset()).dump(1));
  const Dataset d = LoadDatasetFile(path);
  EXPECT_EQ(d.file, path);
  EXPECT_EQ(d.description, "");
  EXPECT_FALSE(d.irregularity.has_value());
  EXPECT_TRUE(d.truth.empty());
  EXPECT_FALSE(d.fit.has_value());
  EXPECT_EQ(d.record.size(), kSamples);
  EXPECT_DOUBLE_EQ(d.record.duration(), 0.5);
  EXPECT_EQ(d.params.v, 50.0);
  ExpectSameDataset(MinimalDataset(), d);
  EXPECT_THAT(DescribeDatasetCapabilities(d),
              AllOf(HasSubstr("no irregularity"), HasSubstr("plotted")));
  EXPECT_EQ(DescribeDatasetCapabilities(FullDataset()), "");
}

// The complete example of docs/dataset-format.md is a valid dataset.
TEST(LoadDatasetFile, DocumentationExampleLoads) {
  const std::string doc = ::railid::testing::ReadFile(
      std::string(RAILID_SOURCE_DIR) + "/docs/dataset-format.md");
  const std::size_t section = doc.find("## Example");
  ASSERT_NE(section, std::string::npos);
  const std::size_t open = doc.find("```json\n", section);
  ASSERT_NE(open, std::string::npos);
  const std::size_t start = open + 8;
  const std::size_t close = doc.find("```", start);
  ASSERT_NE(close, std::string::npos);
  const TempDir dir("railid_dataset");
  const Dataset d = LoadDatasetFile(
      dir.File("example.json", doc.substr(start, close - start)));
  EXPECT_EQ(d.record.size(), 5u);
  ASSERT_TRUE(d.irregularity.has_value());
  EXPECT_EQ(d.irregularity->x_end(), 14.0);
  ASSERT_TRUE(d.fit.has_value());
  EXPECT_EQ(d.fit->free, (std::vector<std::string>{"s", "sH"}));
  EXPECT_EQ(DescribeDatasetCapabilities(d), "");
}

TEST(LoadDatasetFile, FitBlockWithOnlyFree) {
  json j = AsInput(MinimalDataset());
  j["fit"] = {{"free", {"s"}}};
  const Dataset d = DatasetFromJson(j, "d.json");
  ASSERT_TRUE(d.fit.has_value());
  EXPECT_EQ(d.fit->free, std::vector<std::string>{"s"});
  EXPECT_TRUE(d.fit->bounds.empty());
  EXPECT_FALSE(d.fit->band_hz.has_value());
}

TEST(LoadDatasetFile, IntegersAreAccepted) {
  json j = AsInput(MinimalDataset());
  j["record"]["sample_rate"] = 200;
  j["record"]["x0"] = -3;
  j["record"]["contact_force"][1][0] = 90000;
  const Dataset d = DatasetFromJson(j, "d.json");
  EXPECT_EQ(d.record.sample_rate, 200.0);
  EXPECT_EQ(d.record.x0, -3.0);
  EXPECT_EQ(d.record.contact_force[1][0], 90000.0);
}

TEST(DatasetFromJson, WrongFormatString) {
  const InputError e = ErrorWith("/format", "railid-static/1");
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_EQ(e.where(), "/format");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("\"railid-static/1\""),
                    HasSubstr("expected the string \"railid-dataset/1\"")));
  EXPECT_THAT(ErrorWith("/format", 1).detail(), HasSubstr("the format is 1"));
  // A parameter file given as a dataset: the format is reported, not its keys.
  const InputError params = CatchInputError(
      [] { DatasetFromJson(ParseJsonFile(kManchester), "p.json"); });
  EXPECT_EQ(params.where(), "/format");
  EXPECT_THAT(params.detail(),
              AllOf(HasSubstr("missing key \"format\""),
                    HasSubstr("railid-dataset/1")));
}

TEST(DatasetFromJson, ChannelsOfUnequalLength) {
  json j = AsInput(MinimalDataset());
  j["record"]["contact_force"][2].erase(5);
  const InputError e = CatchInputError([&] { DatasetFromJson(j, "b.json"); });
  EXPECT_EQ(e.where(), "/record/contact_force/2");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("wheel 3 has 100 samples but wheel 1 has 101"),
                    HasSubstr("equal lengths")));
}

TEST(DatasetFromJson, NullSamplesAreNaNOnlyWhenAllowed) {
  json j = AsInput(MinimalDataset());
  j["record"]["contact_force"][1][7] = nullptr;
  const InputError e = CatchInputError([&] { DatasetFromJson(j, "n.json"); });
  EXPECT_EQ(e.where(), "/record/contact_force/1/7");
  EXPECT_THAT(e.detail(),
              HasSubstr("null is not a valid wheel 2 contact force"));
  DatasetLoadOptions allow;
  allow.allow_missing_samples = true;
  const Dataset d = DatasetFromJson(j, "n.json", allow);
  EXPECT_TRUE(std::isnan(d.record.contact_force[1][7]));
  EXPECT_EQ(d.record.contact_force[1][6],
            MinimalDataset().record.contact_force[1][6]);
  // Other non-numbers stay errors.
  j["record"]["contact_force"][1][7] = "x";
  EXPECT_EQ(
      CatchInputError([&] { DatasetFromJson(j, "n.json", allow); }).where(),
      "/record/contact_force/1/7");
}

struct BadCase {
  std::string pointer;  // set (or removed when `remove`)
  json value;
  std::string where;
  std::vector<std::string> substrings;  // of the message
  bool remove = false;
};

TEST(DatasetFromJson, EveryErrorPathNamesPointerValueAndUnit) {
  const std::vector<BadCase> cases = {
      {"/recrod", 1, "", {"unknown key \"recrod\"", "did you mean \"record\""}},
      {"/record", {}, "/record", {"missing key \"record\"", "Hz"}, true},
      {"/params", {}, "/params", {"missing key \"params\""}, true},
      {"/description", 3, "/description", {"3", "expected a string"}},
      // The parameter block reports pointers below /params.
      {"/params/track/s", -1, "/params/track/s", {"-1", "N/m^2"}},
      {"/params/contact/sh", 1, "/params/contact", {"did you mean \"sH\""}},
      {"/params/vehicle/l1",
       40.0,
       "/params/vehicle/l5",
       {"bogies overlap", "/params/vehicle/l6", "m"}},
      {"/params/track/I",
       1e300,
       "/params/track/E",
       {"/params/track/E and /params/track/I", "N m^2"}},
      {"/record/sample_rate",
       0,
       "/record/sample_rate",
       {"0", "positive", "Hz"}},
      {"/record/sample_rate",
       "2048",
       "/record/sample_rate",
       {"\"2048\"", "Hz"}},
      {"/record/x0", nullptr, "/record/x0", {"null", "in m"}},
      {"/record/x0", {}, "/record/x0", {"missing key \"x0\"", "m"}, true},
      {"/record/samplerate", 1, "/record", {"did you mean \"sample_rate\""}},
      {"/record/contact_force",
       json::array({json::array({1, 2}), json::array({1, 2})}),
       "/record/contact_force",
       {"an array", "4 arrays", "in N"}},
      {"/record/contact_force/1",
       json::array({1e5}),
       "/record/contact_force/1",
       {"wheel 2 has 1 sample", "at least 2", "in N"}},
      {"/record/contact_force/1", 7, "/record/contact_force/1", {"7", "in N"}},
      {"/record/contact_force/2/31",
       "abc",
       "/record/contact_force/2/31",
       {"\"abc\"", "wheel 3 contact force", "t = 0.155 s", "in N"}},
      {"/record/contact_force/0/100",
       nullptr,
       "/record/contact_force/0/100",
       {"null", "wheel 1", "in N"}},
      {"/irregularity/dx", 0, "/irregularity/dx", {"0", "positive", "m"}},
      {"/irregularity/values/4", true, "/irregularity/values/4", {"true", "m"}},
      {"/truth", 5, "/truth", {"5", "SI units"}},
      {"/truth/sh", 1.0, "/truth/sh", {"\"sh\"", "did you mean \"sH\""}},
      {"/truth/s", -3, "/truth/s", {"-3", "positive", "N/m^2"}},
      {"/truth/kH", -1, "/truth/kH", {"-1", "non-negative", "N s/m"}},
      {"/truth/s", "x", "/truth/s", {"\"x\"", "N/m^2"}},
      {"/fit/free", {}, "/fit/free", {"missing key \"free\""}, true},
      {"/fit/free", json::array(), "/fit/free", {"empty array", "non-empty"}},
      {"/fit/free",
       json::array({"s", "k", "s"}),
       "/fit/free/2",
       {"\"s\"", "already free at /fit/free/0"}},
      {"/fit/free",
       json::array({"s", "kh"}),
       "/fit/free/1",
       {"\"kh\"", "did you mean \"kH\""}},
      {"/fit/free", json::array({3}), "/fit/free/0", {"3", "parameter name"}},
      {"/fit/free", json::array({"zeta"}), "/fit/free/0", {"\"zeta\"", "sH"}},
      {"/fit/boundz", 1, "/fit", {"did you mean \"bounds\""}},
      {"/fit/bounds", json::array(), "/fit/bounds", {"empty array", "object"}},
      {"/fit/bounds/s",
       json::array({1e9, 1e7}),
       "/fit/bounds/s",
       {"[1e+09, 1e+07] N/m^2", "lower < upper"}},
      {"/fit/bounds/s",
       json::array({-1, 1e9}),
       "/fit/bounds/s/0",
       {"-1", "lower bound", "positive", "N/m^2"}},
      {"/fit/bounds/s",
       json::array({0, 1e9}),
       "/fit/bounds/s/0",
       {"0", "positive", "N/m^2"}},
      {"/fit/bounds/k",
       json::array({-1, 1}),
       "/fit/bounds/k/0",
       {"-1", "non-negative", "N s/m^2"}},
      {"/fit/bounds/k",
       json::array({0, "big"}),
       "/fit/bounds/k/1",
       {"\"big\"", "upper bound", "N s/m^2"}},
      {"/fit/bounds/s",
       json::array({1}),
       "/fit/bounds/s",
       {"[1]", "[lower, upper] in N/m^2"}},
      {"/fit/bounds/Thetta3",
       json::array({1, 2}),
       "/fit/bounds/Thetta3",
       {"did you mean \"Theta3\""}},
      {"/fit/band_hz",
       json::array({100, 10}),
       "/fit/band_hz",
       {"[100, 10] Hz", "f_lo < f_hi"}},
      {"/fit/band_hz",
       json::array({-1, 10}),
       "/fit/band_hz/0",
       {"-1", "non-negative", "Hz"}},
      {"/fit/band_hz", 5, "/fit/band_hz", {"5", "Hz"}},
      // kSampleRate = 200 Hz: nothing in the record above 100 Hz.
      {"/fit/band_hz",
       json::array({2, 100.5}),
       "/fit/band_hz/1",
       {"100.5 Hz is above the record's Nyquist frequency 100 Hz",
        "/record/sample_rate 200 Hz"}},
      {"/generator/engine",
       "magic",
       "/generator/engine",
       {"\"magic\"", "\"exact\" or \"fe\""}},
      {"/generator/noise_seed",
       -3,
       "/generator/noise_seed",
       {"-3 is not a valid random seed", "non-negative integer"}},
      {"/generator/noise_sigma",
       -1,
       "/generator/noise_sigma",
       {"-1", "non-negative number in N"}},
      {"/generator/program",
       {},
       "/generator/program",
       {"missing key \"program\""},
       true},
      {"/generator/seed", 1, "/generator", {"unknown key \"seed\""}},
      {"/generator/zero_filled_m",
       -1,
       "/generator/zero_filled_m",
       {"-1", "non-negative number in m"}},
      {"/generator/tensile_contact/force",
       5,
       "/generator/tensile_contact/force",
       {"5 N is not tensile", "< 0 N"}},
      {"/generator/tensile_contact/wheel",
       5,
       "/generator/tensile_contact/wheel",
       {"wheelset number 1..4"}},
      {"/generator/tensile_contact/t",
       {},
       "/generator/tensile_contact/t",
       {"missing key \"t\""},
       true},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.pointer + " = " + c.value.dump());
    const InputError e =
        c.remove ? ErrorWithout(c.pointer) : ErrorWith(c.pointer, c.value);
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.where(), c.where);
    for (const std::string& s : c.substrings) {
      EXPECT_THAT(e.detail(), HasSubstr(s));
    }
  }
}

TEST(LoadDatasetFile, OverflowingNumbersNameTheFieldAndUnit) {
  const TempDir dir("railid_dataset");
  std::string text = DatasetToJson(FullDataset()).dump();
  const struct {
    std::string key_before;  // the value after this text is replaced
    std::string where;
    std::string unit;
  } cases[] = {
      {"\"contact_force\":[[", "/record/contact_force/0/0", "in N"},
      {"\"sample_rate\":", "/record/sample_rate", "in Hz"},
      {"\"E\":", "/params/track/E", "in Pa"},
      {"\"truth\":{\"s\":", "/truth/s", "in N/m^2"},
      {"\"band_hz\":[", "/fit/band_hz/0", "in Hz"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.where);
    std::string bad = text;
    const std::size_t at = bad.find(c.key_before);
    ASSERT_NE(at, std::string::npos);
    bad.insert(at + c.key_before.size(), "1e999");
    // The former number now follows "1e999" and makes it longer; cut it.
    const std::size_t start = at + c.key_before.size() + 5;
    const std::size_t end = bad.find_first_of(",]}", start);
    bad.erase(start, end - start);
    const std::string path = dir.File("overflow.json", bad);
    const InputError e = CatchInputError([&] { LoadDatasetFile(path); });
    EXPECT_EQ(e.where(), c.where);
    EXPECT_THAT(e.detail(), AllOf(HasSubstr("1e999"), HasSubstr(c.unit)));
  }
}

}  // namespace dataset_json_test
}  // namespace railid
