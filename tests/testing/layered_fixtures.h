// SPDX-License-Identifier: MIT
// The published layered track (Zhai's set smeared per metre, both rails,
// docs/parameters.md) as a parameter-file track block, shared by the io and
// cli tests of issue 17.
#ifndef RAILID_TESTING_LAYERED_FIXTURES_H_
#define RAILID_TESTING_LAYERED_FIXTURES_H_

#include <string>

namespace railid {
namespace testing {

/// `track` (a parameter file's "track" object, nlohmann::json or
/// ordered_json) with s and k replaced by a "foundation" of `model`
/// ("two_layer": ballast and subgrade in series; "three_layer": separate).
template <typename Json>
Json LayeredTrackJson(Json track, const std::string& model) {
  track.erase("s");
  track.erase("k");
  Json f = Json::object();
  f["model"] = model;
  f["s_pad"] = 2.1667e8;
  f["k_pad"] = 2.5e5;
  f["m_sleeper"] = 418.3;
  f["s_ballast"] = 1.653e8;
  f["k_ballast"] = 6.79e4;
  if (model == "three_layer") {
    f["s_ballast"] = 4.592e8;
    f["k_ballast"] = 1.96e5;
    f["m_ballast"] = 1771.0;
    f["s_subgrade"] = 2.583e8;
    f["k_subgrade"] = 1.038e5;
  }
  track["foundation"] = f;
  return track;
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTING_LAYERED_FIXTURES_H_
