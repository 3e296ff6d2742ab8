// SPDX-License-Identifier: MIT
// identify simulate reads a sampled profile as it declares and the dataset
// it writes says so: the record of a "bandlimited" profile is the exact
// engine's record of that reading (SynthesizeRecord on the stored profile,
// a second path through the engine), not the linear one's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"
#include "railid/response/record.h"
#include "railid/workflows/simulate.h"

namespace railid {
namespace simulate_interpolation_test {

constexpr const char* kManchester =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";

TEST(Simulate, RecordsAndHonoursTheProfilesInterpolation) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  SimulateOptions o;
  o.duration = 0.5;
  o.x0 = 100.0;
  o.force_resolution = 0.0;
  SampledProfile profile;
  profile.dx = 0.05;
  profile.x_start = 50.0;
  for (int j = 0; j < 2000; ++j)
    profile.values.push_back(1e-4 * std::sin(0.7 * j) +
                             1e-3 * std::sin(0.01 * j));
  const SimulationResult linear = Simulate(p, kManchester, profile, "", o);
  profile.interpolation = ProfileInterpolation::kBandLimited;
  const SimulationResult band = Simulate(p, kManchester, profile, "", o);
  ASSERT_TRUE(band.dataset.irregularity.has_value());
  EXPECT_EQ(band.dataset.irregularity->interpolation,
            ProfileInterpolation::kBandLimited);
  EXPECT_EQ(linear.dataset.irregularity->interpolation,
            ProfileInterpolation::kLinear);
  EXPECT_THAT(DatasetToJson(band.dataset).dump(),
              ::testing::HasSubstr("\"interpolation\":\"bandlimited\""));
  EXPECT_THAT(DatasetToJson(linear.dataset).dump(),
              ::testing::Not(::testing::HasSubstr("interpolation")));
  // The stored (zero-filled) profile through the engine again.
  const CoupledModel model = BuildCoupledModel(p);
  SynthesisOptions s;
  s.sample_rate = o.sample_rate;
  s.samples = band.dataset.record.size();
  s.lead_in = band.lead_in.seconds;
  s.oversampling = o.oversampling;
  s.coverage_end = band.dataset.irregularity->x_end();
  const SynthesizedRecord again =
      SynthesizeRecord(model, *band.dataset.irregularity, o.x0.value(), s);
  double diff = 0.0, between = 0.0;
  for (int i = 0; i < 4; ++i) {
    for (std::size_t n = 0; n < again.contact_force[i].size(); ++n) {
      diff = std::max(diff,
                      std::abs(again.contact_force[i][n] -
                               band.dataset.record.contact_force[i][n]));
      between = std::max(between,
                         std::abs(linear.dataset.record.contact_force[i][n] -
                                  band.dataset.record.contact_force[i][n]));
    }
  }
  EXPECT_LT(diff, 1e-6);  // N
  EXPECT_GT(between, 1e3 * diff + 1.0);
}

}  // namespace simulate_interpolation_test
}  // namespace railid
