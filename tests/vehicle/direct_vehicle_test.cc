// SPDX-License-Identifier: MIT
// The Newton-Euler vehicle against closed-form statics of a statically
// determinate four-axle vehicle, and structural properties of M, C, K.
#include "railid/vehicle/direct_vehicle.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>

namespace railid {
namespace direct_vehicle_test {

constexpr double kTolerance = 1e-12;

TEST(DirectVehicle, MatricesAreSymmetricAndDefinite) {
  Parameters<double> p;
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  EXPECT_TRUE(d.K.isApprox(d.K.transpose(), kTolerance));
  EXPECT_TRUE(d.C.isApprox(d.C.transpose(), kTolerance));
  const VehicleMatrix<double> K = d.K + p.contact.sH * d.E.transpose() * d.E;
  const Eigen::SelfAdjointEigenSolver<VehicleMatrix<double>> stiffness(K);
  EXPECT_GT(stiffness.eigenvalues().minCoeff(), 0.0);
  // Without contact springs K is singular in exactly four directions: bounce
  // and pitch of the whole vehicle, and each bogie pitching about its
  // secondary point with its wheelsets following (the secondary is a single
  // vertical spring, so it resists no bogie pitch).
  const Eigen::SelfAdjointEigenSolver<VehicleMatrix<double>> free(d.K);
  int zero = 0;
  for (int i = 0; i < kVehicleDofs; ++i) {
    if (std::abs(free.eigenvalues()(i)) < 1e-9 * free.eigenvalues().maxCoeff())
      ++zero;
  }
  EXPECT_EQ(zero, 4);
}

TEST(DirectVehicle, StaticsMatchClosedFormOfDeterminateVehicle) {
  // Symmetric vehicle, rigid rail: each secondary carries M3 g / 2, each
  // primary (M3 / 4 + M_b / 2) g, each contact that plus m g.
  Parameters<double> p;
  const auto& veh = p.vehicle;
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  const VehicleMatrix<double> K = d.K + p.contact.sH * d.E.transpose() * d.E;
  const VehicleVector<double> q = K.partialPivLu().solve(d.f);
  const double secondary = veh.M[2] * p.g / 2;
  const double primary = (veh.M[2] / 4 + veh.M[0] / 2) * p.g;
  const double contact = primary + veh.m[0] * p.g;
  const double Z = contact / p.contact.sH;
  const double bogie = Z + primary / veh.s[0];
  const double carbody = bogie + secondary / veh.s[4];
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(q(i), Z, kTolerance * Z);
  EXPECT_NEAR(q(kBogie1Z), bogie, kTolerance * bogie);
  EXPECT_NEAR(q(kBogie2Z), bogie, kTolerance * bogie);
  EXPECT_NEAR(q(kCarbodyZ), carbody, kTolerance * carbody);
  for (int psi : {kBogie1Psi, kBogie2Psi, kCarbodyPsi}) {
    EXPECT_NEAR(q(psi), 0.0, 1e-15);
  }
}

TEST(DirectVehicle, DragMomentPitchesBodiesFrontUp) {
  // A positive moment h a v^2 (eq. 7) raises the front: psi > 0 means the
  // front point z_1 (or z_5) moves up, i.e. less downward displacement.
  Parameters<double> p;
  p.vehicle.h[2] = 1.5;
  p.vehicle.a[2] = 2.0;
  p.v = 80;
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  EXPECT_DOUBLE_EQ(d.f(kCarbodyPsi), 1.5 * 2.0 * 80 * 80);
  const VehicleMatrix<double> K = d.K + p.contact.sH * d.E.transpose() * d.E;
  const VehicleVector<double> q = K.partialPivLu().solve(d.f);
  EXPECT_GT(q(kCarbodyPsi), 0.0);
  const Eigen::Matrix<double, 6, 1> z = BodyPointMap(p) * q;
  EXPECT_LT(z(4), z(5));
}

TEST(DirectVehicle, DofNames) {
  EXPECT_EQ(std::string(VehicleDofName(kWheelset1)), "Z1");
  EXPECT_EQ(std::string(VehicleDofName(kBogie2Psi)), "psi2");
  EXPECT_EQ(std::string(VehicleDofName(kCarbodyZ)), "z03");
}

}  // namespace direct_vehicle_test
}  // namespace railid
