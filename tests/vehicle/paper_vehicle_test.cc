// SPDX-License-Identifier: MIT
// The paper's submodule reduction (eqs. 11-15, sec. 2.3) against the
// independent Newton-Euler assembly, and the errata it needs.
#include "railid/vehicle/paper_vehicle.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <complex>

#include "railid/vehicle/direct_vehicle.h"
#include "railid/vehicle/vehicle_modes.h"
#include "testing/test_util.h"

namespace railid {
namespace paper_vehicle_test {

using ::railid::testing::UnsymmetricVehicle;

constexpr double kTolerance = 1e-12;
constexpr double kEigenTolerance = 1e-9;  // issue: 20 eigenvalues to 1e-9

Parameters<double> Manchester() { return Parameters<double>(); }

/// Rigid-rail static solution of the direct formulation: K q = f.
Eigen::Vector4d DirectRigidRailLoads(const Parameters<double>& p) {
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  const VehicleMatrix<double> K = d.K + p.contact.sH * d.E.transpose() * d.E;
  const VehicleVector<double> q = K.partialPivLu().solve(d.f);
  return p.contact.sH * d.E * q;
}

TEST(PaperVehicle, StaticLoadsEqualNewtonEuler) {
  for (const Parameters<double>& p : {Manchester(), UnsymmetricVehicle()}) {
    const PaperVehicle<double> paper = AssemblePaperVehicle(p);
    const Eigen::Vector4d direct = DirectRigidRailLoads(p);
    for (int i = 0; i < 4; ++i) {
      // Eq. (18): eta_0i = m_i g + f_i.
      const double load = p.vehicle.m[i] * p.g + paper.f(i);
      EXPECT_NEAR(load, direct(i), kTolerance * std::abs(direct(i))) << i;
    }
  }
}

TEST(PaperVehicle, SubmoduleSolvesNewtonEulerBox) {
  // Eq. (11) with the corrected F3 moment (erratum 2) solved as a 2 x 2
  // linear system for arbitrary accelerations and F3 must equal eq. (12).
  const double m = 2900, Theta = 1600, l1 = 1.1, l2 = 1.5, h = 0.4, a = 0.7,
               v = 60, g = 9.81;
  const Submodule<double> sub = MakeSubmodule(m, Theta, l1, l2, h, a, v, g);
  const double u1dd = 0.37, u2dd = -0.21, F3 = 4.1e4;
  const double psidd = (u2dd - u1dd) / (l1 + l2);
  const double u0dd = (l2 * u1dd + l1 * u2dd) / (l1 + l2);
  // F1 + F2 = m (g - u0'') + F3;  F1 l1 - F2 l2 = Theta psi'' - h a v^2 + F3
  // (l1 - l2)/2.
  Eigen::Matrix2d lhs;
  lhs << 1, 1, l1, -l2;
  const Eigen::Vector2d rhs(m * (g - u0dd) + F3,
                            Theta * psidd - h * a * v * v + F3 * (l1 - l2) / 2);
  const Eigen::Vector2d newton = lhs.lu().solve(rhs);
  const Eigen::Vector2d paper = sub.A * Eigen::Vector2d(u1dd, u2dd) + sub.b +
                                F3 / 2 * Eigen::Vector2d(1, 1);
  EXPECT_NEAR(paper(0), newton(0), kTolerance * std::abs(newton(0)));
  EXPECT_NEAR(paper(1), newton(1), kTolerance * std::abs(newton(1)));
}

TEST(PaperVehicle, Erratum1PrintedWeightSignGivesNegativeLoads) {
  // As printed: b_i = ((-1)^i h a v^2 - m l1 l2 g / l_i) / (l1 + l2).
  const Parameters<double> p = Manchester();
  const auto& veh = p.vehicle;
  auto printed_b = [&](int j) {
    const double l1 = veh.l[2 * j], l2 = veh.l[2 * j + 1], m = veh.M[j];
    return Eigen::Vector2d(-m * l1 * l2 * p.g / l1 / (l1 + l2),
                           -m * l1 * l2 * p.g / l2 / (l1 + l2));
  };
  const Eigen::Vector2d b1 = printed_b(0), b3 = printed_b(2);
  const double printed_load = veh.m[0] * p.g + b1(0) + 0.5 * b3(0);
  EXPECT_LT(printed_load, 0.0);  // a wheel pulling the rail up
  const double total_weight = Derive(p).total_weight;
  EXPECT_GT(std::abs(4 * printed_load - total_weight), 0.5 * total_weight);
  // Corrected: positive loads that sum to the weight.
  const PaperVehicle<double> paper = AssemblePaperVehicle(p);
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const double load = veh.m[i] * p.g + paper.f(i);
    EXPECT_GT(load, 0.0);
    sum += load;
  }
  EXPECT_NEAR(sum, total_weight, kTolerance * total_weight);
}

TEST(PaperVehicle, Erratum2PrintedF3MomentContradictsEquation12) {
  // Eq. (11) as printed (+F3 (l1 - l2)/2) gives F3 shares other than the
  // 1/2, 1/2 of eq. (12) whenever l1 != l2.
  const double l1 = 1.1, l2 = 1.5, F3 = 4.1e4;
  Eigen::Matrix2d lhs;
  lhs << 1, 1, l1, -l2;
  const Eigen::Vector2d printed =
      lhs.lu().solve(Eigen::Vector2d(F3, -F3 * (l1 - l2) / 2));
  const Eigen::Vector2d corrected =
      lhs.lu().solve(Eigen::Vector2d(F3, F3 * (l1 - l2) / 2));
  EXPECT_NEAR(corrected(0), F3 / 2, kTolerance * F3);
  EXPECT_NEAR(corrected(1), F3 / 2, kTolerance * F3);
  EXPECT_GT(std::abs(printed(0) - F3 / 2), 0.05 * F3);
}

std::vector<std::complex<double>> DirectRigidRailEigenvalues(
    const Parameters<double>& p) {
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  const Eigen::MatrixXd K = d.K + p.contact.sH * d.E.transpose() * d.E;
  const Eigen::MatrixXd C = d.C + p.contact.kH * d.E.transpose() * d.E;
  return StateSpaceEigenvalues(d.M, C, K);
}

TEST(PaperVehicle, RigidRailEigenvaluesEqualNewtonEuler) {
  for (const Parameters<double>& p : {Manchester(), UnsymmetricVehicle()}) {
    const PaperRigidRailEquations<double> eq = AssemblePaperRigidRail(p);
    std::vector<std::complex<double>> paper =
        StateSpaceEigenvalues(eq.Mp, eq.Cp, eq.Kp);
    const std::vector<std::complex<double>> direct =
        DirectRigidRailEigenvalues(p);
    ASSERT_EQ(paper.size(), 20u);
    ASSERT_EQ(direct.size(), 20u);
    // Match each direct eigenvalue to the nearest unused paper eigenvalue.
    for (const std::complex<double>& lambda : direct) {
      auto nearest =
          std::min_element(paper.begin(), paper.end(), [&](auto a, auto b) {
            return std::abs(a - lambda) < std::abs(b - lambda);
          });
      EXPECT_LE(std::abs(*nearest - lambda), kEigenTolerance * std::abs(lambda))
          << "lambda = " << lambda << ", nearest paper eigenvalue " << *nearest;
      paper.erase(nearest);
    }
  }
}

TEST(PaperVehicle, RigidRailStaticSolutionEqualsNewtonEuler) {
  const Parameters<double> p = UnsymmetricVehicle();
  const PaperRigidRailEquations<double> eq = AssemblePaperRigidRail(p);
  const VehicleVector<double> y = eq.Kp.partialPivLu().solve(eq.Fp);
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  const VehicleMatrix<double> K = d.K + p.contact.sH * d.E.transpose() * d.E;
  const VehicleVector<double> q = K.partialPivLu().solve(d.f);
  const Eigen::Matrix<double, 6, 1> z = BodyPointMap(p) * q;
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(y(i), z(i), kTolerance * std::abs(z(i)));
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(y(6 + i), q(i), kTolerance * std::abs(q(i)));
}

}  // namespace paper_vehicle_test
}  // namespace railid
