// SPDX-License-Identifier: MIT
// The coverage rule (RequireIrregularityCoverage, data/dataset.h), with the
// wheel span computed here from the parameter values rather than with
// Derive(): from the trailing wheel at the first sample minus the lead-in to
// the leading wheel at the last sample.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "io/dataset_fixtures.h"
#include "railid/core/error.h"
#include "testing/test_util.h"

namespace railid {
namespace coverage_test {

using ::railid::testing::AsInput;
using ::railid::testing::CatchInputError;
using ::railid::testing::FullDataset;
using ::railid::testing::kX0;
using ::railid::testing::MinimalDataset;
using ::railid::testing::Number;
using ::railid::testing::Profile;
using ::testing::AllOf;
using ::testing::HasSubstr;

struct Span {
  double lo, hi;
};
Span WheelSpan(const Dataset& d, double lead_in) {
  const auto& l = d.params.vehicle.l;
  const double l_1 = l[4] + (l[0] + l[1]) / 2.0;   // leading wheel
  const double l_4 = -l[5] - (l[2] + l[3]) / 2.0;  // trailing wheel
  const double duration =
      static_cast<double>(d.record.size() - 1) / d.record.sample_rate;
  return {d.record.x0 - d.params.v * lead_in + l_4,
          d.record.x0 + d.params.v * duration + l_1};
}

TEST(RequireIrregularityCoverage, ShortfallAtTheStart) {
  Dataset d = FullDataset();
  d.file = "c.json";
  const Span need = WheelSpan(d, 0.0);
  EXPECT_NEAR(need.lo, -5.78, 1e-12);
  EXPECT_NEAR(need.hi, 40.78, 1e-12);
  d.irregularity = Profile(-3.0, 0.25, 221);  // [-3, 52] m
  const double expected = -3.0 - need.lo;     // 2.78 m
  const InputError e = CatchInputError(
      [&] { RequireIrregularityCoverage(d, 0.0, "record synthesis"); });
  EXPECT_EQ(e.file(), "c.json");
  EXPECT_EQ(e.where(), "/irregularity");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr(Number(expected) + " m short at the start"),
                    HasSubstr("covers x = [-3, 52] m"),
                    HasSubstr("record synthesis"),
                    ::testing::Not(HasSubstr("at the end"))));
  // The loader applies the same rule (no lead-in).
  const InputError load =
      CatchInputError([&] { DatasetFromJson(AsInput(d), "c.json"); });
  EXPECT_EQ(load.where(), "/irregularity");
  EXPECT_THAT(load.detail(), HasSubstr(Number(expected) + " m short"));
}

TEST(RequireIrregularityCoverage, LeadInShortfallAtBothEnds) {
  Dataset d = FullDataset();
  constexpr double kLeadIn = 0.4;              // [s]: 20 m at 50 m/s
  d.irregularity = Profile(-10.0, 0.25, 201);  // [-10, 40] m
  const Span need = WheelSpan(d, kLeadIn);
  const double short_start = -10.0 - need.lo;  // 15.78 m
  const double short_end = need.hi - 40.0;     // 0.78 m
  EXPECT_NEAR(short_start, 15.78, 1e-12);
  const InputError e = CatchInputError(
      [&] { RequireIrregularityCoverage(d, kLeadIn, "record synthesis"); });
  EXPECT_EQ(e.where(), "/irregularity");
  EXPECT_THAT(
      e.detail(),
      AllOf(HasSubstr(Number(short_start) + " m short at the start and " +
                      Number(short_end) + " m short at the end"),
            HasSubstr("t in [-0.4, 0.5] s"),
            HasSubstr("x = [" + Number(need.lo) + ", " + Number(need.hi) +
                      "] m")));
}

TEST(RequireIrregularityCoverage, ExactCoveragePasses) {
  Dataset d = FullDataset();
  constexpr double kLeadIn = 0.25;
  const Span need = WheelSpan(d, kLeadIn);
  const double dx = 0.01;
  const auto n =
      static_cast<std::size_t>(std::ceil((need.hi - need.lo) / dx)) + 1;
  d.irregularity = Profile(need.lo, dx, n);
  EXPECT_NO_THROW(RequireIrregularityCoverage(d, kLeadIn, "record synthesis"));
  // One grid point less is 'short at the end'.
  d.irregularity->values.resize(n - 1);
  EXPECT_THAT(CatchInputError([&] {
                RequireIrregularityCoverage(d, kLeadIn, "x");
              }).detail(),
              HasSubstr("m short at the end"));
}

TEST(RequireIrregularityCoverage, StationaryVehicleNeedsOnlyTheWheelPoints) {
  Dataset d = FullDataset();
  d.params.v = 0.0;
  d.irregularity = Profile(kX0 - 10.78, 21.56 / 100.0, 101);
  EXPECT_NO_THROW(RequireIrregularityCoverage(d, 5.0, "record synthesis"));
}

TEST(RequireIrregularityCoverage, MissingIrregularityNamesThePurpose) {
  Dataset d = MinimalDataset();
  d.file = "m.json";
  const Span need = WheelSpan(d, 1.0);
  const InputError e = CatchInputError([&] {
    RequireIrregularityCoverage(d, 1.0, "the frequency-response fit");
  });
  EXPECT_EQ(e.file(), "m.json");
  EXPECT_EQ(e.where(), "/irregularity");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("the frequency-response fit needs the rail "
                              "irregularity"),
                    HasSubstr("x = [" + Number(need.lo) + ", " +
                              Number(need.hi) + "] m")));
}

}  // namespace coverage_test
}  // namespace railid
