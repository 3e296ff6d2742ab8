// SPDX-License-Identifier: MIT
// Rigid-rail modes of published vehicles against the reference eigen-analysis
// in shared/reference/physics-references.md sec. 2.1 (10-DOF in-plane model,
// wheelsets on linearised Hertz springs; |lambda| / 2 pi, zeta = -Re/|lambda|).
#include "railid/vehicle/vehicle_modes.h"

#include <gtest/gtest.h>

#include <map>

#include "railid/io/params_json.h"

namespace railid {
namespace vehicle_modes_test {

constexpr double kFrequencyTolerance = 2e-3;  // relative; table has 3-4 digits
constexpr double kDampingTolerance = 2e-3;    // absolute

struct Expected {
  const char* name;
  double frequency_hz;
  double damping_ratio;  // < 0: not given in the table
};

void ExpectModes(const std::vector<VehicleMode>& modes,
                 const std::vector<Expected>& expected) {
  for (const Expected& e : expected) {
    const VehicleMode* best = nullptr;
    for (const VehicleMode& m : modes) {
      if (m.name != e.name) continue;
      if (!best || std::abs(m.natural_frequency_hz - e.frequency_hz) <
                       std::abs(best->natural_frequency_hz - e.frequency_hz)) {
        best = &m;
      }
    }
    ASSERT_NE(best, nullptr) << "no mode named " << e.name;
    EXPECT_NEAR(best->natural_frequency_hz,
                e.frequency_hz,
                kFrequencyTolerance * e.frequency_hz)
        << e.name;
    if (e.damping_ratio >= 0) {
      EXPECT_NEAR(best->damping_ratio, e.damping_ratio, kDampingTolerance)
          << e.name;
    }
  }
}

TEST(VehicleModes, ManchesterCoachOnRigidRail) {
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  // The reference used sH = 2 x 1.1088e9 N/m (Zhai's Hertz constant at the
  // 54.55 kN static wheel load, R = 0.46 m): docs/parameters.md.
  p.contact.sH = 2.2176e9;
  const std::vector<VehicleMode> modes = RigidTrackModes(p);
  ASSERT_EQ(modes.size(), 10u);  // all ten pairs under-damped
  ExpectModes(modes,
              {{"carbody_bounce", 1.079, 0.134},
               {"carbody_pitch", 1.309, 0.162},
               {"bogie_bounce", 7.36, -1},
               {"bogie_pitch", 11.61, 0.121},
               {"wheelset_bounce", 176.1, 0.002}});
  int bogie_bounce = 0, wheelset = 0;
  for (const VehicleMode& m : modes) {
    if (m.name == "bogie_bounce") {
      ++bogie_bounce;
      EXPECT_NEAR(m.natural_frequency_hz, 7.365, 0.01);
      EXPECT_NEAR(m.damping_ratio, 0.24, 0.01);
    }
    if (m.name == "wheelset_bounce") ++wheelset;
  }
  EXPECT_EQ(bogie_bounce, 2);
  EXPECT_EQ(wheelset, 4);
}

TEST(VehicleModes, AveS103CoachOnRigidRail) {
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/ave_s103_ballasted.json");
  p.contact.sH = 2 * 1.2386e9;  // reference table's Hertz stiffness at 76.03 kN
  ExpectModes(RigidTrackModes(p),
              {{"carbody_bounce", 0.807, 0.128},
               {"carbody_pitch", 1.097, 0.174},
               {"bogie_bounce", 6.285, -1},  // zeta "~0.30"

               {"bogie_pitch", 10.52, 0.275},
               {"wheelset_bounce", 186.8, 0.005}});
  for (const VehicleMode& m : RigidTrackModes(p)) {
    if (m.name == "bogie_bounce") {
      EXPECT_NEAR(m.damping_ratio, 0.30, 0.01);
    }
  }
}

TEST(VehicleModes, BounceMatchesSeriesSpringEstimate) {
  // Independent estimate: a carbody quarter on secondary in series with
  // primary and contact springs; exact in the limit of light bogies.
  Parameters<double> p;
  p.vehicle.M[0] = p.vehicle.M[1] = 1e-3;
  p.vehicle.Theta[0] = p.vehicle.Theta[1] = 1e-3;
  for (double& m : p.vehicle.m) m = 1e-3;
  for (double& k : p.vehicle.k) k = 0;
  const auto& veh = p.vehicle;
  const double per_bogie =
      1 / (1 / veh.s[4] + 1 / (2 * veh.s[0]) + 1 / (2 * p.contact.sH));
  const double expected = std::sqrt(2 * per_bogie / veh.M[2]) / (2 * M_PI);
  bool found = false;
  for (const VehicleMode& m : RigidTrackModes(p)) {
    if (m.name == "carbody_bounce") {
      EXPECT_NEAR(m.natural_frequency_hz, expected, 1e-6 * expected);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace vehicle_modes_test
}  // namespace railid
