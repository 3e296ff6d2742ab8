// SPDX-License-Identifier: MIT
// Stability versus speed: no instability below the track's critical speed
// (Metrikine & Popp 1999: instability needs v above the minimum phase
// velocity of the waves), and a critical speed above it that the bisection
// locates where the least-damped mode crosses Re w = 0.
#include "railid/spectrum/stability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "railid/io/params_json.h"

namespace railid {
namespace stability_test {

Parameters<double> Manchester() {
  return LoadParametersFile(RAILID_SOURCE_DIR
                            "/datasets/params/manchester_ballasted.json");
}

TEST(Stability, ManchesterCoachIsStableAtRealisticSpeeds) {
  StabilityOptions options;
  options.v_min = 0;
  options.v_max = 100;
  options.steps = 3;
  const StabilityResult r = ComputeStability(Manchester(), options);
  EXPECT_TRUE(r.all_certified);
  EXPECT_FALSE(r.critical_speed.has_value());
  ASSERT_EQ(r.points.size(), 3u);
  for (const StabilityPoint& point : r.points)
    EXPECT_LT(point.max_real_part, 0.0);
}

TEST(Stability, CriticalSpeedAboveTheTrackCriticalSpeed) {
  // Lightly damped foundation (zeta = 0.05): the wheelsets radiate anomalous
  // Doppler waves above v_cr and destabilise (physics-references sec. 1.4).
  Parameters<double> p = Manchester();
  const double rhoA = p.track.rho * p.track.A;
  p.track.k = 0.05 * 2 * std::sqrt(p.track.s * rhoA);
  const double v_cr = Derive(p).v_cr;
  StabilityOptions options;
  options.v_min = 0.5 * v_cr;
  options.v_max = 2.0 * v_cr;
  options.steps = 7;
  options.speed_tolerance = 1e-2;
  const StabilityResult r = ComputeStability(p, options);
  ASSERT_TRUE(r.critical_speed.has_value());
  EXPECT_GT(*r.critical_speed, v_cr);
  // At the critical speed the least-damped mode sits on the imaginary axis.
  ASSERT_TRUE(r.critical_mode.has_value());
  Parameters<double> at = p;
  at.v = *r.critical_speed - options.speed_tolerance;
  SpectrumOptions region = options.spectrum;
  double below = -INFINITY;
  for (const CoupledMode& m : ComputeSpectrum(at, region).modes)
    below = std::max(below, m.w.real());
  EXPECT_LT(below, 0.0);
  EXPECT_GE(r.critical_mode->w.real(), 0.0);
  EXPECT_LT(r.critical_mode->w.real(), 0.05 * std::abs(r.critical_mode->w));
}

}  // namespace stability_test
}  // namespace railid
