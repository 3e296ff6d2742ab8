// SPDX-License-Identifier: MIT
// The railid-study/1 loader: the bundled examples load; every kind of bad
// input is an InputError naming the file and the JSON pointer.
#include "railid/io/study_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "testing/test_util.h"

namespace railid {
namespace study_json_test {

using ::railid::testing::CatchInputError;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kStudies = RAILID_SOURCE_DIR "/datasets/studies/";
const std::string kParams =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";

std::string Study(const std::string& variables,
                  const std::string& objective,
                  const std::string& extra = "") {
  return "{\"format\": \"railid-study/1\", \"params\": \"" + kParams +
         "\", \"variables\": " + variables + ", \"objective\": " + objective +
         ", \"speeds\": [50]" + extra + "}";
}

const std::string kVariables =
    "{\"secondary_k\": {\"set\": [\"k5\", \"k6\"], \"bounds\": [5e3, 2e5]}}";
const std::string kObjective =
    "{\"maximize\": \"min_damping_ratio\", \"band_hz\": [0, 20]}";

InputError LoadError(const std::string& text) {
  const TempDir dir;
  const std::string path = dir.File("study.json", text);
  return CatchInputError([&] { LoadStudyFile(path); });
}

TEST(StudyJson, BundledExamplesLoad) {
  for (const char* name : {"manchester_damping_stability.json",
                           "soft_track_primary_stiffness.json",
                           "ride_vs_wheel_force.json"}) {
    const railid::Study s = LoadStudyFile(kStudies + name);
    EXPECT_EQ(s.variables.size(), 2u) << name;
    EXPECT_FALSE(s.objective.terms.empty()) << name;
  }
  const railid::Study s =
      LoadStudyFile(kStudies + "manchester_damping_stability.json");
  EXPECT_EQ(s.variables[0].name, "primary_k");
  EXPECT_EQ(s.variables[0].parameters.size(), 4u);
  EXPECT_TRUE(s.variables[0].log_scale);
  EXPECT_EQ(s.variables[0].start, 8000.0);  // k1 of the parameter file
  EXPECT_EQ(s.constraints[0].quantity.kind, QuantityKind::kModalFrequency);
  EXPECT_EQ(s.constraints[0].quantity.mode_name, "carbody_bounce");
  EXPECT_EQ(s.speeds, (std::vector<double>{30, 50, 70}));
}

TEST(StudyJson, MinimalStudyDefaults) {
  const TempDir dir;
  const railid::Study s =
      LoadStudyFile(dir.File("s.json", Study(kVariables, kObjective)));
  EXPECT_EQ(s.algorithm.name, "GN_DIRECT_L");  // no constraints
  EXPECT_EQ(s.objective.terms[0].quantity.band_hz[1], 20.0);
  EXPECT_TRUE(s.objective.maximize);
}

TEST(StudyJson, ErrorsNameThePointerAndTheProblem) {
  struct Case {
    std::string text, where, says;
  };
  const std::vector<Case> cases = {
      {Study(kVariables, kObjective, ", \"speedz\": 1"),
       "",
       "unknown key \"speedz\" (did you mean \"speeds\"?)"},
      {Study(kVariables, "{\"maximize\": \"min_damping_ration\"}"),
       "/objective/maximize",
       "did you mean \"min_damping_ratio\""},
      {Study("{\"a\": {\"set\": [\"k7\"], \"bounds\": [1, 2]}}", kObjective),
       "/variables/a/set/0",
       "paper parameter"},
      {Study("{\"a\": {\"set\": [\"k5\"], \"bounds\": [2, 1]}}", kObjective),
       "/variables/a/bounds",
       "not below"},
      {Study("{\"a\": {\"set\": [\"k5\"], \"bounds\": [-1, 1]}}", kObjective),
       "/variables/a/bounds/0",
       "N s/m"},
      {Study("{\"a\": {\"set\": [\"k5\", \"s5\"], \"bounds\": [1, 2]}}",
             kObjective),
       "/variables/a/set/1",
       "N/m"},
      {Study(kVariables,
             kObjective,
             ", \"constraints\": [{\"quantity\": \"carbody_bounce_hz\", "
             "\"min\": 0.8}], \"algorithm\": {\"name\": \"GN_DIRECT_L\"}"),
       "/algorithm/name",
       "cannot handle the study's constraints"},
      {Study(kVariables,
             kObjective,
             ", \"constraints\": [{\"quantity\": \"carbody_bounce_hz\"}]"),
       "/constraints/0",
       "needs \"min\", \"max\""},
      {Study(kVariables,
             "{\"minimize\": \"wheel_force_rms\", \"irregularity\": "
             "{\"spectrum\": \"german_lo\"}}"),
       "/objective/irregularity/spectrum",
       "did you mean \"german_low\""},
      {Study(kVariables,
             "{\"minimize\": \"wheel_force_rms\", \"band_hz\": [0, 20]}"),
       "/objective/irregularity",
       "missing key"},
      {Study(kVariables, "{\"maximize\": \"critical_speed\"}"),
       "/objective/speed_range",
       "m/s"},
      {std::regex_replace(
           Study(kVariables, kObjective), std::regex("\\[50\\]"), "[50, 0]"),
       "/speeds/1",
       "m/s"},
      {Study(kVariables,
             "{\"minimize\": [{\"quantity\": \"wheel_force_rms\"}]}"),
       "/objective/minimize/0/weight",
       "missing key"},
      {"{\"format\": \"railid-study/2\"}", "/format", "railid-study/1"},
  };
  for (const Case& c : cases) {
    const InputError e = LoadError(c.text);
    EXPECT_EQ(e.where(), c.where) << c.text << "\n" << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.says)) << c.text;
    EXPECT_THAT(e.file(), HasSubstr("study.json"));
  }
}

TEST(StudyJson, DesignBoxCornersMustBeValidParameterSets) {
  // l5 = 0.5 m makes the bogies overlap (L2 < L3) at the lower corner.
  const InputError e = LoadError(
      Study("{\"arm\": {\"set\": [\"l5\", \"l6\"], \"bounds\": [0.5, 9.5]}}",
            kObjective));
  EXPECT_THAT(e.what(), HasSubstr("corner"));
}

}  // namespace study_json_test
}  // namespace railid
