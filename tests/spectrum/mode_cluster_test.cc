// SPDX-License-Identifier: MIT
// ClusterModes (spectrum/spectrum.h): near-multiple roots shown once,
// whether the zero finder separated their zeros or not.
#include <gtest/gtest.h>

#include <complex>

#include "railid/io/params_json.h"
#include "railid/spectrum/spectrum.h"

namespace railid {
namespace mode_cluster_test {

CoupledMode Mode(std::complex<double> w, int multiplicity = 1) {
  CoupledMode m{};
  m.w = w;
  m.multiplicity = multiplicity;
  return m;
}

TEST(ClusterModes, GroupsZerosWithinTheRelativeToleranceOnly) {
  Spectrum s;
  s.modes = {Mode({-11.1262, 44.575}),
             Mode({-10.964, 44.7156}),  // 0.5 % away: another mode
             Mode({-8.58689, 71.8729}, 2),
             Mode({-17.49025110, 274.81871599}),
             Mode({-17.49025110, 274.81871734}),  // 1.3e-6 away
             Mode({-18.88172, 284.74405}),
             Mode({-18.88174, 284.74405}),   // 2e-5 away, 7e-8 relative
             Mode({-18.88176, 284.74405})};  // a triple
  const std::vector<ModeCluster> c = ClusterModes(s);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].members, std::vector<int>({0}));
  EXPECT_EQ(c[1].members, std::vector<int>({1}));
  EXPECT_EQ(c[2].members, std::vector<int>({2}));
  EXPECT_EQ(c[2].multiplicity, 2);
  EXPECT_EQ(c[2].split, 0.0);
  EXPECT_EQ(c[3].members, std::vector<int>({3, 4}));
  EXPECT_EQ(c[3].multiplicity, 2);
  EXPECT_NEAR(c[3].split, 1.35e-6, 1e-8);
  EXPECT_EQ(c[4].members, std::vector<int>({5, 6, 7}));
  EXPECT_EQ(c[4].multiplicity, 3);
  EXPECT_NEAR(c[4].split, 4e-5, 1e-9);
  // A looser tolerance joins the two bogie-bounce zeros as well.
  EXPECT_EQ(ClusterModes(s, 1e-2).size(), 4u);
}

TEST(ClusterModes, TheFourWheelsetsOfTheManchesterCoach) {
  // At 50 m/s the zero finder separates the two wheelset-bounce pairs into
  // simple zeros a hair apart and finds bogie pitch as one double zero;
  // both kinds come out as clusters of multiplicity 2 and the total is the
  // certified count.
  const Spectrum s = ComputeSpectrum(LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json"));
  ASSERT_TRUE(s.certified);
  int total = 0;
  int wheelset_clusters = 0;
  for (const ModeCluster& c : ClusterModes(s)) {
    total += c.multiplicity;
    if (s.modes[c.members[0]].name == "wheelset_bounce") {
      ++wheelset_clusters;
      EXPECT_EQ(c.multiplicity, 2);
    }
  }
  EXPECT_EQ(total, s.certified_count);
  EXPECT_EQ(wheelset_clusters, 2);
}

}  // namespace mode_cluster_test
}  // namespace railid
