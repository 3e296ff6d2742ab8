// SPDX-License-Identifier: MIT
// Hermite beam elements and the moving window of the finite-element track.
#include "railid/fe/fe_track.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "railid/fe/fe_band.h"

namespace railid {
namespace fe_track_test {

TEST(Hermite, ElementMatricesHaveRigidModesAndTheRightMass) {
  const double h = 0.3, EI = 1.2e7, mu = 120.0;
  const Eigen::Matrix4d K = HermiteStiffness(EI, h);
  const Eigen::Matrix4d M = HermiteMass(mu, h);
  // Translation and rotation about the left node store no energy.
  EXPECT_LT((K * Eigen::Vector4d(1, 0, 1, 0)).norm(), 1e-6);
  EXPECT_LT((K * Eigen::Vector4d(0, 1, h, 1)).norm(), 1e-6);
  // Total mass.
  EXPECT_NEAR(Eigen::Vector4d(1, 0, 1, 0).dot(M * Eigen::Vector4d(1, 0, 1, 0)),
              mu * h,
              1e-12 * mu * h);
  // Shape functions interpolate a cubic exactly, slopes are derivatives.
  const auto w = [](double x) { return 0.3 + 2 * x - x * x + 4 * x * x * x; };
  const auto dw = [](double x) { return 2 - 2 * x + 12 * x * x; };
  const Eigen::Vector4d nodal(w(0), dw(0), w(h), dw(h));
  for (double xi : {0.0, 0.21, 0.5, 0.93, 1.0}) {
    EXPECT_NEAR(HermiteShape(xi, h).dot(nodal), w(xi * h), 1e-12);
    EXPECT_NEAR(HermiteSlope(xi, h).dot(nodal), dw(xi * h), 1e-12);
  }
}

TEST(FeTrackWindow, MatricesAreShiftInvariantAndPointsInterpolate) {
  Parameters<double> p;
  FeWindowLayout layout;
  layout.element_size = 0.1;
  layout.nodes_per_cell = 6;
  layout.cells = 30;
  layout.absorber_length = 3.0;
  layout.absorber_damping = 1e5;
  FeSupport s = DiscreteSupport();
  s.segments.push_back({10.0, 12.0, {}, {}});
  s.segments.back().seat.pad_stiffness = 5e7;
  const FeTrackWindow w(p, s, layout);
  Eigen::SparseMatrix<double> M1, C1, K1, M2, C2, K2;
  w.Assemble(600, &M1, &C1, &K1);  // x = 60 m: past the segment
  w.Assemble(1206, &M2, &C2, &K2);
  EXPECT_EQ(w.Signature(600), w.Signature(1206));
  EXPECT_EQ((K1 - K2).norm(), 0.0);
  EXPECT_EQ((C1 - C2).norm(), 0.0);
  EXPECT_NE(w.Signature(0), w.Signature(600));  // the window at 0 holds it
  EXPECT_EQ(HalfBandwidth(K1), 5);
  const FePoint pt = w.Locate(0, 1.23);
  EXPECT_NEAR(pt.shape.sum() - pt.shape(1) - pt.shape(3), 1.0, 1e-12);
  EXPECT_GT(pt.flexibility, 0.0);
  EXPECT_NEAR(w.Locate(0, 1.2).flexibility, 0.0, 1e-20);  // at a node
}

}  // namespace fe_track_test
}  // namespace railid
