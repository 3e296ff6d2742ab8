// SPDX-License-Identifier: MIT
// Support descriptions of the finite-element engine: Zhai's defaults
// doubled for the two-rail beam, segment lookup, and the strict JSON reader
// (file, JSON pointer, value and unit in every message).
#include "railid/fe/fe_support.h"
#include "railid/io/fe_support_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "railid/io/json_input.h"
#include "testing/test_util.h"

namespace railid {
namespace fe_support_test {

using testing::CatchInputError;
using ::testing::HasSubstr;

FeSupport Parse(const std::string& text) {
  Parameters<double> p;
  return FeSupportFromJson(ParseJsonText(text, "s.json"), "s.json", p);
}

TEST(FeSupport, DiscreteDefaultsAreZhaisPerRailValuesDoubled) {
  const RailSeatValues v = DiscreteSupport().seat;
  EXPECT_EQ(v.pad_stiffness, 2 * 6.5e7);
  EXPECT_EQ(v.pad_damping, 2 * 7.5e4);
  EXPECT_EQ(v.sleeper_mass, 2 * 125.5);
  EXPECT_EQ(v.ballast_mass, 2 * 531.4);
  EXPECT_EQ(v.ballast_stiffness, 2 * 1.3775e8);
  EXPECT_EQ(v.ballast_damping, 2 * 5.88e4);
  EXPECT_EQ(v.subgrade_stiffness, 2 * 7.75e7);
  EXPECT_EQ(v.subgrade_damping, 2 * 3.115e4);
  EXPECT_EQ(DiscreteSupport().spacing, 0.6);
}

TEST(FeSupport, ContinuousTakesTheParameterSetsFoundation) {
  Parameters<double> p;
  p.track.s = 7e7;
  p.track.k = 4e4;
  const FeSupport s = ContinuousSupport(p);
  EXPECT_EQ(s.type, FeSupportType::kContinuous);
  EXPECT_EQ(s.WinklerAt(123.0).s, 7e7);
  EXPECT_EQ(s.WinklerAt(123.0).k, 4e4);
}

TEST(FeSupport, SegmentsOverrideTheDefaultsOnHalfOpenIntervals) {
  const FeSupport s = Parse(R"({"format": "railid-fe-support/1",
      "type": "discrete", "spacing": 0.65,
      "default": {"pad_stiffness": 1e8},
      "segments": [{"x_start": 10, "x_end": 20, "ballast_stiffness": 5e7},
                   {"x_start": 20, "x_end": 25, "sleeper_mass": 300}]})");
  EXPECT_EQ(s.spacing, 0.65);
  EXPECT_EQ(s.SegmentAt(9.99), -1);
  EXPECT_EQ(s.SegmentAt(10.0), 0);
  EXPECT_EQ(s.SegmentAt(20.0), 1);
  EXPECT_EQ(s.SegmentAt(25.0), -1);
  EXPECT_EQ(s.SeatAt(0.0).pad_stiffness, 1e8);
  EXPECT_EQ(s.SeatAt(15.0).ballast_stiffness, 5e7);
  EXPECT_EQ(s.SeatAt(15.0).pad_stiffness, 1e8);  // from the default block
  EXPECT_EQ(s.SeatAt(22.0).sleeper_mass, 300.0);
  EXPECT_EQ(s.SeatAt(22.0).ballast_stiffness, 2.755e8);
}

TEST(FeSupport, RejectsBadFilesNamingThePathAndUnit) {
  struct Case {
    std::string text, where, what;
  };
  const std::string head = R"({"format": "railid-fe-support/1", )";
  for (const Case& c : std::vector<Case>{
           {R"({"type": "discrete"})", "/format", "format"},
           {R"({"format": "railid-fe-support/2", "type": "discrete"})",
            "/format",
            "railid-fe-support/1"},
           {head + R"("type": "sleepers"})", "/type", "discrete"},
           {head + R"("type": "continuous", "spacing": 0.6})",
            "/spacing",
            "discrete support"},
           {head + R"("type": "discrete", "spacing": -0.6})", "/spacing", "m"},
           {head + R"("type": "discrete", "default": {"s": 1e8}})",
            "/default",
            "s"},
           {head + R"("type": "discrete", "default": {"pad_stiffness": 0}})",
            "/default/pad_stiffness",
            "N/m"},
           {head + R"("type": "continuous", "default": {"k": -1}})",
            "/default/k",
            "N s/m^2"},
           {head + R"("type": "discrete", "segments": [{"x_start": 5,
              "x_end": 4}]})",
            "/segments/0/x_end",
            "x_start"},
           {head + R"("type": "discrete", "segments": [
              {"x_start": 0, "x_end": 10}, {"x_start": 9, "x_end": 12}]})",
            "/segments/1/x_start",
            "overlap"},
           {head + R"("type": "discrete", "segments": [{"x_start": 0}]})",
            "/segments/0/x_end",
            "x_end"},
       }) {
    const InputError e = CatchInputError([&] { Parse(c.text); });
    EXPECT_EQ(e.file(), "s.json") << c.text;
    EXPECT_EQ(e.where(), c.where) << c.text << ": " << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.what)) << c.text;
  }
}

TEST(FeSupport, StiffnessPerMetreForTheMeshAndMarginRules) {
  const FeSupport d = DiscreteSupport();
  EXPECT_DOUBLE_EQ(d.RailStiffnessPerMetre(), 1.3e8 / 0.6);
  EXPECT_DOUBLE_EQ(d.StaticStiffnessPerMetre(),
                   1.0 / (0.6 * (1 / 1.3e8 + 1 / 2.755e8 + 1 / 1.55e8)));
}

}  // namespace fe_support_test
}  // namespace railid
