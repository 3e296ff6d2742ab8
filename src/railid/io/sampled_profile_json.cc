// SPDX-License-Identifier: MIT
// The sampled-profile block {"x_start", "dx", "values", "interpolation"}
// shared by dataset files and irregularity files (io/irregularity_json.h).
#include <cmath>
#include <string>

#include "railid/io/irregularity_json.h"
#include "railid/io/json_input.h"

namespace railid {

SampledProfile SampledProfileFromJson(const nlohmann::json& j,
                                      const std::string& file,
                                      const std::string& pointer) {
  const JsonPath at{file, pointer};
  ReadObjectKeys(
      j,
      at,
      "the sampled irregularity profile",
      {{"x_start", true, "position of the first sample, m"},
       {"dx", true, "sample spacing, m"},
       {"values", true, "irregularity samples, m"},
       {"interpolation", false, "\"linear\" (default) or \"bandlimited\""}});
  SampledProfile profile;
  profile.x_start =
      ReadNumberMember(j, "x_start", at, {"position of the first sample", "m"});
  profile.dx = ReadNumberMember(
      j, "dx", at, {"sample spacing", "m", NumberSign::kPositive});
  const nlohmann::json& values = j.at("values");
  const JsonPath values_at = at.Child("values");
  if (!values.is_array()) {
    values_at.Fail(DescribeJsonValue(values) +
                   ": expected an array of irregularity samples in m");
  }
  if (values.size() < 2) {
    values_at.Fail("an array of " + std::to_string(values.size()) +
                   " samples: expected at least 2 irregularity samples in m");
  }
  profile.values.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    profile.values.push_back(ReadNumber(
        values[i], values_at.Child(i), {"irregularity sample", "m"}));
  }
  if (!std::isfinite(profile.x_end())) {
    values_at.Fail("the profile's end x_start + (n - 1) dx is not finite");
  }
  if (j.contains("interpolation")) {
    const nlohmann::json& name = j.at("interpolation");
    const std::string text = name.is_string() ? name.get<std::string>() : "";
    if (text == ProfileInterpolationName(ProfileInterpolation::kLinear)) {
      profile.interpolation = ProfileInterpolation::kLinear;
    } else if (text ==
               ProfileInterpolationName(ProfileInterpolation::kBandLimited)) {
      profile.interpolation = ProfileInterpolation::kBandLimited;
    } else {
      at.Child("interpolation")
          .Fail(DescribeJsonValue(name) +
                ": expected \"linear\" (piecewise linear between the "
                "samples) or \"bandlimited\" (the samples of an anti-alias "
                "filtered profile)");
    }
  }
  return profile;
}

nlohmann::ordered_json SampledProfileToJson(const SampledProfile& profile) {
  nlohmann::ordered_json j;
  j["x_start"] = profile.x_start;
  j["dx"] = profile.dx;
  j["values"] = profile.values;
  // Linear is the default and is not written, so that files without the
  // field round-trip byte for byte.
  if (profile.interpolation != ProfileInterpolation::kLinear)
    j["interpolation"] = ProfileInterpolationName(profile.interpolation);
  return j;
}

}  // namespace railid
