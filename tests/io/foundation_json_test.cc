// SPDX-License-Identifier: MIT
// track.foundation in parameter files (issue 17): the Winkler default keeps
// today's files and bytes; two_layer and three_layer load their layers, write
// them back exactly, refuse s and k, and every bad input names its pointer,
// value and unit.

// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build many json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "railid/core/error.h"
#include "railid/io/params_json.h"
#include "testing/layered_fixtures.h"
#include "testing/test_util.h"

namespace railid {
namespace foundation_json_test {

using nlohmann::json;
using ::railid::testing::CatchInputError;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kManchester = std::string(RAILID_SOURCE_DIR) +
                                "/datasets/params/manchester_ballasted.json";

json Manchester() { return ParseJsonFile(kManchester); }

json Layered(const std::string& model) {
  json j = Manchester();
  j["track"] = testing::LayeredTrackJson(j["track"], model);
  return j;
}

InputError Error(const json& j) {
  return CatchInputError([&] { ParametersFromJson(j, "bad.json"); });
}

TEST(Foundation, WinklerIsTheDefaultAndExplicitWinklerIsTheSame) {
  const Parameters<double> implicit = ParametersFromJson(Manchester(), "a");
  json j = Manchester();
  j["track"]["foundation"] = {{"model", "winkler"}};
  const Parameters<double> explicit_ = ParametersFromJson(j, "b");
  EXPECT_EQ(implicit.track.foundation, FoundationModel::kWinkler);
  EXPECT_EQ(explicit_.track.foundation, FoundationModel::kWinkler);
  EXPECT_EQ(explicit_.track.s, 9.4e7);
  // Written back without a foundation key: today's bytes.
  EXPECT_EQ(ParametersToJson(explicit_).dump(),
            ParametersToJson(implicit).dump());
  EXPECT_FALSE(ParametersToJson(implicit)["track"].contains("foundation"));
  // Winkler needs s and k and allows no layers.
  j["track"].erase("s");
  EXPECT_EQ(Error(j).where(), "/track/s");
  j = Manchester();
  j["track"]["foundation"] = {{"model", "winkler"}, {"s_pad", 1e8}};
  EXPECT_EQ(Error(j).where(), "/track/foundation/s_pad");
  EXPECT_THAT(Error(j).detail(),
              HasSubstr("a layer of the two_layer and three_layer models, not "
                        "of winkler"));
}

TEST(Foundation, TwoAndThreeLayersLoadAndRoundTripExactly) {
  const Parameters<double> two = ParametersFromJson(Layered("two_layer"), "a");
  EXPECT_EQ(two.track.foundation, FoundationModel::kTwoLayer);
  EXPECT_EQ(two.track.layers.s_pad, 2.1667e8);
  EXPECT_EQ(two.track.layers.m_sleeper, 418.3);
  EXPECT_EQ(two.track.layers.k_ballast, 6.79e4);
  // No Winkler values: NaN, so that no engine can use them by accident.
  EXPECT_TRUE(std::isnan(two.track.s));
  EXPECT_TRUE(std::isnan(two.track.k));
  EXPECT_TRUE(std::isnan(two.track.layers.m_ballast));
  const nlohmann::ordered_json out = ParametersToJson(two);
  std::vector<std::string> keys;
  for (const auto& item : out["track"].items()) keys.push_back(item.key());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"rho", "A", "I", "E", "foundation"}));
  EXPECT_EQ(out["track"]["foundation"]["model"], "two_layer");
  json expected = Layered("two_layer");
  expected["g"] = 9.81;
  EXPECT_EQ(json::parse(out.dump()), expected);

  Parameters<double> three = ParametersFromJson(Layered("three_layer"), "a");
  EXPECT_EQ(three.track.foundation, FoundationModel::kThreeLayer);
  EXPECT_EQ(three.track.layers.k_subgrade, 1.038e5);
  const Parameters<double> again =
      ParametersFromJson(json::parse(ParametersToJson(three).dump()), "b");
  ForEachFoundationParameter(again.track.layers, [&](int i, const double& x) {
    EXPECT_EQ(x, ExtendedParameterByIndex(three, kNumParameters + i))
        << FoundationParameterTable()[i].name;
  });
}

TEST(Foundation, LayeredTrackRefusesWinklerValues) {
  json j = Layered("two_layer");
  j["track"]["s"] = 1e8;
  InputError e = Error(j);
  EXPECT_EQ(e.where(), "/track/s");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("track.foundation.model = two_layer"),
                    HasSubstr("remove s")));
  j = Layered("three_layer");
  j["track"]["k"] = 1e5;
  e = Error(j);
  EXPECT_EQ(e.where(), "/track/k");
  EXPECT_THAT(e.detail(), HasSubstr("damping"));
}

TEST(Foundation, StrictLayerValidation) {
  json j = Layered("two_layer");
  j["track"]["foundation"].erase("k_ballast");
  InputError e = Error(j);
  EXPECT_EQ(e.where(), "/track/foundation/k_ballast");
  EXPECT_THAT(e.detail(), HasSubstr("missing key \"k_ballast\""));
  EXPECT_THAT(e.detail(), HasSubstr("N s/m^2"));

  j = Layered("two_layer");
  j["track"]["foundation"]["m_ballast"] = 1771.0;
  e = Error(j);
  EXPECT_EQ(e.where(), "/track/foundation/m_ballast");
  EXPECT_THAT(e.detail(), HasSubstr("three_layer"));

  j = Layered("two_layer");
  j["track"]["foundation"]["model"] = "two-layer";
  e = Error(j);
  EXPECT_EQ(e.where(), "/track/foundation/model");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("\"two-layer\""), HasSubstr("\"two_layer\"")));

  j = Layered("two_layer");
  j["track"]["foundation"].erase("model");
  EXPECT_EQ(Error(j).where(), "/track/foundation");
  EXPECT_THAT(Error(j).detail(), HasSubstr("no \"model\""));

  j = Layered("two_layer");
  j["track"]["foundation"] = 3;
  EXPECT_EQ(Error(j).where(), "/track/foundation");

  j = Layered("two_layer");
  j["track"]["foundation"]["s_pad"] = -1.0;
  e = Error(j);
  EXPECT_EQ(e.where(), "/track/foundation/s_pad");
  EXPECT_THAT(e.detail(), HasSubstr("N/m^2"));

  j = Layered("two_layer");
  j["track"]["foundation"]["k_pad"] = 0.0;  // dampers may be zero
  EXPECT_EQ(ParametersFromJson(j, "a").track.layers.k_pad, 0.0);
  j["track"]["foundation"]["m_sleeper"] = 0.0;  // masses may not
  EXPECT_EQ(Error(j).where(), "/track/foundation/m_sleeper");

  j = Layered("three_layer");
  j["track"]["foundation"]["s_subgrade"] = "x";
  EXPECT_EQ(Error(j).where(), "/track/foundation/s_subgrade");
}

TEST(Foundation, SpecsOverridesAndExtendedNames) {
  const std::optional<NumberSpec> spec =
      ParameterSpecAt("/track/foundation/m_sleeper");
  ASSERT_TRUE(spec.has_value());
  EXPECT_EQ(spec->unit, "kg/m");

  EXPECT_EQ(ExtendedParameterIndex("rho"), 0);
  EXPECT_EQ(ExtendedParameterIndex("v"), kNumParameters - 1);
  EXPECT_EQ(ExtendedParameterIndex("s_pad"), kNumParameters);
  EXPECT_EQ(ExtendedParameterIndex("k_subgrade"), kNumExtendedParameters - 1);
  EXPECT_EQ(ExtendedParameterIndex("s_pads"), -1);
  EXPECT_EQ(ParameterIndex("s_pad"), -1);  // the paper's 43 are unchanged
  for (int i = 0; i < kNumExtendedParameters; ++i) {
    EXPECT_EQ(ExtendedParameterIndex(ExtendedParameterName(i)), i);
  }

  const Parameters<double> two = ParametersFromJson(Layered("two_layer"), "a");
  const Parameters<double> set =
      ApplyParameterOverrides(two, {"s_pad=3e8", "m_sleeper=400"}, "--set");
  EXPECT_EQ(set.track.layers.s_pad, 3e8);
  EXPECT_EQ(set.track.layers.m_sleeper, 400.0);
  EXPECT_EQ(set.track.foundation, FoundationModel::kTwoLayer);

  InputError e = CatchInputError(
      [&] { ApplyParameterOverrides(two, {"m_ballast=10"}, "--set"); });
  EXPECT_EQ(e.where(), "--set");
  EXPECT_THAT(e.detail(), HasSubstr("not a layer of"));
  e = CatchInputError(
      [&] { ApplyParameterOverrides(two, {"s=1e8"}, "--set"); });
  EXPECT_THAT(e.detail(), HasSubstr("remove s"));
  e = CatchInputError([&] {
    ApplyParameterOverrides(
        LoadParametersFile(kManchester), {"s_pad=1e8"}, "--set");
  });
  EXPECT_THAT(e.detail(), HasSubstr("model = winkler"));
  e = CatchInputError(
      [&] { ApplyParameterOverrides(two, {"s_pad=-4"}, "--set"); });
  EXPECT_EQ(e.where(), "--set");

  // Cast carries the model and the layers (double -> double here).
  const Parameters<double> cast = set.Cast<double>();
  EXPECT_EQ(cast.track.foundation, FoundationModel::kTwoLayer);
  EXPECT_EQ(cast.track.layers.s_pad, 3e8);
}

TEST(Foundation, RefusalNamesTheEngineAndThePointer) {
  const Parameters<double> two = ParametersFromJson(Layered("two_layer"), "a");
  const InputError e = CatchInputError(
      [&] { RequireWinklerFoundation(two.track, "FRF", "p.json", "/params"); });
  EXPECT_EQ(e.file(), "p.json");
  EXPECT_EQ(e.where(), "/params/track/foundation/model");
  EXPECT_EQ(e.detail(),
            "track.foundation.model = two_layer: the FRF engine supports only "
            "winkler so far (issue 17)");
  EXPECT_NO_THROW(RequireWinklerFoundation(
      LoadParametersFile(kManchester).track, "FRF", "p.json"));
}

}  // namespace foundation_json_test
}  // namespace railid
