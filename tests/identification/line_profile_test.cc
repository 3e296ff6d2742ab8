// SPDX-License-Identifier: MIT
// Line profiles: window splitting against hand-computed positions and
// sample indices, the option errors, the bad-data checks, and acceptance 1
// of the line-profile issue on a finite-element record with a soft spot
// (truth s(x) known exactly: continuous Winkler support, soft_spot_dataset.h).
#include "railid/identification/line_profile.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "railid/coupled/static_solution.h"
#include "testing/soft_spot_dataset.h"
#include "testing/test_util.h"

namespace railid {
namespace line_profile_test {

using ::testing::HasSubstr;

// 100 Hz at 10 m/s: 10 samples per metre.
ForceRecord Record(std::size_t n, double x0) {
  ForceRecord r;
  r.sample_rate = 100.0;
  r.x0 = x0;
  for (auto& c : r.contact_force) c.assign(n, 0.0);
  return r;
}

TEST(SplitWindows, WholeWindowsAtHandComputedSamples) {
  // 1000 samples = [5, 105) m; 30 m windows every 20 m start at 5, 25, 45,
  // 65 (85 + 30 > 105); 300 samples each from 0, 200, 400, 600.
  const auto w = SplitWindows(Record(1000, 5.0), 10.0, 30.0, 20.0, 2.0);
  ASSERT_EQ(w.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(w[k].index, k);
    EXPECT_DOUBLE_EQ(w[k].x_start, 5.0 + 20.0 * k);
    EXPECT_DOUBLE_EQ(w[k].x_end, 35.0 + 20.0 * k);
    EXPECT_EQ(w[k].first_sample, 200u * k);
    EXPECT_EQ(w[k].samples, 300u);
  }
}

TEST(SplitWindows, StepsOffTheSampleGridRoundUpToTheFirstSampleInside) {
  // step 12.34 m: window k starts at sample ceil(123.4 k), i.e. 0, 124, 247,
  // 371, 494, 617 (k = 5 is 617.0 exactly: not rounded up to 618); k = 6
  // would end at 104.04 m > 100 m.
  const auto w = SplitWindows(Record(1000, 0.0), 10.0, 30.0, 12.34, 2.0);
  ASSERT_EQ(w.size(), 6u);
  const std::size_t first[] = {0, 124, 247, 371, 494, 617};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(w[k].first_sample, first[k]) << k;
    // Ends at ceil(123.4 k + 300): 300, 424, 547, 671, 794, 917.
    EXPECT_EQ(w[k].samples, 300u) << k;
  }
  // Window 1: [12.34, 42.34) m holds samples 124..423 (x = n / 10).
  EXPECT_EQ(w[1].first_sample + w[1].samples, 424u);
  // A window exactly as long as the record is the only one.
  EXPECT_EQ(SplitWindows(Record(1000, 0.0), 10.0, 100.0, 50.0, 2.0).size(), 1u);
}

TEST(SplitWindows, BadOptionsNameTheOptionValueAndUnit) {
  const ForceRecord r = Record(1000, 0.0);
  struct Case {
    double window, step, band_lo;
    const char* option;
    const char* text;
  } cases[] = {
      {0.0, 10.0, 2.0, "window", "0 m: expected a window length > 0 m"},
      {-5.0, 10.0, 2.0, "window", "-5 m"},
      {30.0, 0.0, 2.0, "step", "0 m: expected a step > 0 m"},
      {30.0, 40.0, 2.0, "step", "40 m is longer than the window (30 m)"},
      {20.0, 10.0, 2.0, "window", "expected at least 256 samples"},
      {30.0, 10.0, 0.5, "window", "at least two of its periods, 4 s"},
      {120.0, 10.0, 2.0, "window", "longer than the record (100 m"},
  };
  for (const Case& c : cases) {
    const InputError e = testing::CatchInputError(
        [&] { SplitWindows(r, 10.0, c.window, c.step, c.band_lo); });
    EXPECT_EQ(e.where(), c.option) << c.window << " " << c.step;
    EXPECT_THAT(e.detail(), HasSubstr(c.text));
  }
}

TEST(ChainCount, CeilingOfWindowsOverChain) {
  EXPECT_EQ(ChainCount(39, 8), 5);
  EXPECT_EQ(ChainCount(40, 8), 5);
  EXPECT_EQ(ChainCount(41, 8), 6);
  EXPECT_EQ(ChainCount(3, 1), 3);
}

TEST(CheckWindowData, NamesTheWheelAndWhereForEachKindOfBadData) {
  // Live-looking channels: static load plus a 1 % oscillation.
  const std::array<double, 4> load = {80e3, 81e3, 82e3, 83e3};
  ForceRecord r = Record(1000, 0.0);
  for (int i = 0; i < 4; ++i)
    for (std::size_t n = 0; n < 1000; ++n)
      r.contact_force[i][n] = load[i] * (1.0 + 0.01 * std::sin(0.3 * n + i));
  ProfileWindow w;
  w.first_sample = 100;
  w.samples = 300;
  EXPECT_EQ(CheckWindowData(r, 10.0, w, load), "");

  ForceRecord nan = r;
  for (std::size_t n = 250; n < 260; ++n)
    nan.contact_force[1][n] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CheckWindowData(nan, 10.0, w, load),
            "wheel 2: 10 missing (null or non-finite) samples, the first at "
            "t = 2.5 s, x = 25 m");
  // Outside the window it does not matter.
  w.first_sample = 300;
  EXPECT_EQ(CheckWindowData(nan, 10.0, w, load), "");
  w.first_sample = 100;

  ForceRecord held = r;
  for (std::size_t n = 380; n < 420; ++n) held.contact_force[2][n] = 0.0;
  EXPECT_THAT(CheckWindowData(held, 10.0, w, load),
              HasSubstr("wheel 3: dropout, 16 or more equal samples (0 N) "
                        "from t = 3.8 s, x = 38 m"));

  // A gain error (a channel at a quarter of its load) with live dynamics.
  ForceRecord gain = r;
  for (double& f : gain.contact_force[3]) f *= 0.25;
  EXPECT_THAT(CheckWindowData(gain, 10.0, w, load),
              HasSubstr("wheel 4: dropout, the mean 20"));

  // A flat channel that is not an exact repeat (rounding jitter only).
  ForceRecord flat = r;
  for (std::size_t n = 0; n < 1000; ++n)
    flat.contact_force[0][n] = load[0] + ((n % 2) ? 1e-3 : -1e-3);
  EXPECT_THAT(CheckWindowData(flat, 10.0, w, load),
              HasSubstr("wheel 1: dropout, the channel is flat"));
}

// Acceptance 1: the soft spot's position within one window step, its
// stiffness within 10 %, elsewhere within 5 %.
constexpr double kSoftTolerance = 0.10;   // issue: soft section
constexpr double kStiffTolerance = 0.05;  // issue: elsewhere
// A window is "outside the transitions" when its wheels' span, widened by
// the length over which the rail's deflection under a load decays by e^-12
// (12 / beta, beta = (s / 4 EI)^(1/4) = 1.15 1/m at 9e7 N/m^2: ~10 m), is
// clear of [900, 1150] m.
constexpr double kInfluenceLength = 10.0;

TEST(LineProfile, FindsTheSoftSpotOfAnFeRecord) {
  const Dataset d = testing::SoftSpotDataset();
  LineProfileOptions o;
  o.window = 100.0;
  o.step = 50.0;
  o.fit.free = {"s", "k"};
  const LineProfileSummary s = FitLineProfile(d, o, 1);
  ASSERT_EQ(s.windows.size(), 39u);  // [0, 100) .. [1900, 2000)
  EXPECT_EQ(s.ok, 39);
  const DerivedQuantities<double> q = Derive(d.params);
  const double l_min = *std::min_element(q.L.begin(), q.L.end());
  const double l_max = *std::max_element(q.L.begin(), q.L.end());
  const double mid_s = 0.5 * (testing::kSoftSpotStiff + testing::kSoftSpotSoft);
  int stiff_checked = 0, soft_checked = 0;
  double soft_from = NAN, soft_to = NAN;  // detected edges [m]
  for (std::size_t k = 0; k < s.windows.size(); ++k) {
    const WindowResult& r = s.windows[k];
    ASSERT_EQ(r.status, WindowStatus::kOk) << r.reason;
    const double est = r.estimate[0];
    const double lo = r.window.x_start + l_min - kInfluenceLength;
    const double hi = r.window.x_end + l_max + kInfluenceLength;
    if (hi <= testing::kSoftSpotStart || lo >= testing::kSoftSpotRampEnd) {
      EXPECT_NEAR(est / testing::kSoftSpotStiff, 1.0, kStiffTolerance)
          << "window " << k;
      ++stiff_checked;
    }
    if (r.window.x_start >= testing::kSoftSpotStart &&
        r.window.x_end <= testing::kSoftSpotEnd) {
      EXPECT_NEAR(est / testing::kSoftSpotSoft, 1.0, kSoftTolerance)
          << "window " << k;
      ++soft_checked;
    }
    // Edges: halfway between the centres of neighbouring windows on either
    // side of the midpoint stiffness.
    if (k == 0) continue;
    const WindowResult& p = s.windows[k - 1];
    const double centre = 0.5 * (r.window.x_start + r.window.x_end);
    const double previous = 0.5 * (p.window.x_start + p.window.x_end);
    if (p.estimate[0] >= mid_s && est < mid_s)
      soft_from = 0.5 * (centre + previous);
    if (p.estimate[0] < mid_s && est >= mid_s)
      soft_to = 0.5 * (centre + previous);
  }
  EXPECT_GE(stiff_checked, 30);
  EXPECT_EQ(soft_checked, 3);  // [900, 1000), [950, 1050), [1000, 1100)
  // True edges: the step at 900 m and the ramp's midpoint value at 1125 m.
  EXPECT_NEAR(soft_from, testing::kSoftSpotStart, o.step);
  EXPECT_NEAR(soft_to,
              0.5 * (testing::kSoftSpotEnd + testing::kSoftSpotRampEnd),
              o.step);
}

}  // namespace line_profile_test
}  // namespace railid
