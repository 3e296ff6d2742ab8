// SPDX-License-Identifier: MIT
// The "interpolation" field of a sampled profile (io/sampled_profile_json.cc)
// in irregularity files and in the irregularity block of railid-dataset/1:
// "linear" by default and then not written back, "bandlimited" round-trips,
// anything else is an InputError at the field naming both choices.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "io/dataset_fixtures.h"
#include "railid/core/error.h"
#include "railid/io/dataset_json.h"
#include "railid/io/irregularity_json.h"
#include "railid/io/json_input.h"
#include "testing/test_util.h"

namespace railid {
namespace profile_interpolation_test {

using ::testing::HasSubstr;

SampledProfile FromText(const std::string& text) {
  return std::get<SampledProfile>(
      IrregularityFromJson(ParseJsonText(text, "irr.json"), "irr.json"));
}

TEST(ProfileInterpolation, DefaultIsLinearAndIsNotWritten) {
  const SampledProfile p =
      FromText(R"({"x_start": 0, "dx": 0.5, "values": [1e-3, 2e-3]})");
  EXPECT_EQ(p.interpolation, ProfileInterpolation::kLinear);
  EXPECT_FALSE(SampledProfileToJson(p).contains("interpolation"));
  const SampledProfile q = FromText(
      R"({"x_start": 0, "dx": 0.5, "values": [1e-3, 2e-3],
          "interpolation": "linear"})");
  EXPECT_EQ(q.interpolation, ProfileInterpolation::kLinear);
  EXPECT_EQ(SampledProfileToJson(q).dump(), SampledProfileToJson(p).dump());
}

TEST(ProfileInterpolation, BandLimitedRoundTrips) {
  const SampledProfile p = FromText(
      R"({"x_start": 0, "dx": 0.5, "values": [1e-3, 2e-3],
          "interpolation": "bandlimited"})");
  EXPECT_EQ(p.interpolation, ProfileInterpolation::kBandLimited);
  const std::string text = SampledProfileToJson(p).dump();
  EXPECT_THAT(text, HasSubstr("\"interpolation\":\"bandlimited\""));
  EXPECT_EQ(FromText(text).interpolation, ProfileInterpolation::kBandLimited);

  // In a dataset: written, read back; absent in the linear dataset's text.
  Dataset d = testing::FullDataset();
  const std::string linear_text = DatasetToJson(d).dump();
  EXPECT_THAT(linear_text, ::testing::Not(HasSubstr("interpolation")));
  d.irregularity->interpolation = ProfileInterpolation::kBandLimited;
  const Dataset back = DatasetFromJson(testing::AsInput(d), "d.json");
  ASSERT_TRUE(back.irregularity.has_value());
  EXPECT_EQ(back.irregularity->interpolation,
            ProfileInterpolation::kBandLimited);
  EXPECT_EQ(back.irregularity->values, d.irregularity->values);
}

TEST(ProfileInterpolation, OtherValuesAreInputErrorsAtTheField) {
  for (const std::string value : {R"("cubic")", R"("Linear")", "1", "null"}) {
    const InputError e = testing::CatchInputError([&] {
      FromText(R"({"x_start": 0, "dx": 0.5, "values": [1e-3, 2e-3],
                   "interpolation": )" +
               value + "}");
    });
    EXPECT_EQ(e.where(), "/interpolation") << value;
    EXPECT_THAT(e.what(), HasSubstr("\"linear\"")) << value;
    EXPECT_THAT(e.what(), HasSubstr("\"bandlimited\"")) << value;
  }
  Dataset d = testing::FullDataset();
  nlohmann::json j = testing::AsInput(d);
  j["irregularity"]["interpolation"] = "sinc";
  const InputError e =
      testing::CatchInputError([&] { DatasetFromJson(j, "d.json"); });
  EXPECT_EQ(e.file(), "d.json");
  EXPECT_EQ(e.where(), "/irregularity/interpolation");
  EXPECT_THAT(e.what(), HasSubstr("\"sinc\""));
}

}  // namespace profile_interpolation_test
}  // namespace railid
