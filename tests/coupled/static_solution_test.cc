// SPDX-License-Identifier: MIT
// The static solution (paper eq. 18) against equilibrium, Hetenyi's closed
// form, the independent Newton-Euler formulation, and for Jet derivatives.
#include "railid/coupled/static_solution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ceres/jet.h"
#include "railid/core/error.h"
#include "railid/io/params_json.h"
#include "testing/test_util.h"

namespace railid {
namespace static_solution_test {

constexpr double kTolerance = 1e-12;
constexpr double kFormulationTolerance = 1e-10;

std::vector<std::string> DatasetFiles() {
  return testing::BundledParameterFiles();
}

// The shared unsymmetric vehicle with the values these tests were written
// for: the default damping and contact, and a higher speed (more drag).
Parameters<double> UnsymmetricVehicleWithDrag() {
  Parameters<double> p = testing::UnsymmetricVehicle();
  p.vehicle.k = VehicleParameters<double>().k;
  p.contact = ContactParameters<double>();
  p.v = 90.0;
  return p;
}

double Sum(const std::array<double, 4>& x) { return x[0] + x[1] + x[2] + x[3]; }

TEST(StaticSolution, ContactForcesSumToWeight) {
  for (const std::string& file : DatasetFiles()) {
    const Parameters<double> p = LoadParametersFile(file);
    const double W = Derive(p).total_weight;
    EXPECT_NEAR(Sum(SolveStaticPaper(p).contact_force), W, kTolerance * W)
        << file;
    EXPECT_NEAR(Sum(SolveStaticDirect(p).contact_force), W, kTolerance * W)
        << file;
  }
  const Parameters<double> p = UnsymmetricVehicleWithDrag();
  const double W = Derive(p).total_weight;
  EXPECT_NEAR(Sum(SolveStaticPaper(p).contact_force), W, kTolerance * W);
}

TEST(StaticSolution, PitchMomentsBalanceWithAirDrag) {
  // Whole vehicle, moments about the carbody centre (front-up positive):
  // contact forces push up at L_i, weights pull down at the mass centres,
  // and the drag couples h_j a_j v^2 (eq. 7) add.
  const Parameters<double> p = UnsymmetricVehicleWithDrag();
  const DerivedQuantities<double> d = Derive(p);
  const auto& veh = p.vehicle;
  for (const auto& sol : {SolveStaticPaper(p), SolveStaticDirect(p)}) {
    double moment = 0, scale = 0;
    for (int i = 0; i < 4; ++i) {
      moment += (sol.contact_force[i] - veh.m[i] * p.g) * d.L[i];
      scale += std::abs(sol.contact_force[i] * d.L[i]);
    }
    for (int j = 0; j < 2; ++j) moment -= veh.M[j] * p.g * d.bogie_x[j];
    for (int j = 0; j < 3; ++j) moment += veh.h[j] * veh.a[j] * p.v * p.v;
    EXPECT_NEAR(moment, 0.0, kTolerance * scale);
  }
  // The drag does shift load: front axles lighter than without it.
  Parameters<double> no_drag = p;
  no_drag.vehicle.a = {0, 0, 0};
  EXPECT_LT(SolveStaticPaper(p).contact_force[0],
            SolveStaticPaper(no_drag).contact_force[0]);
}

TEST(StaticSolution, PaperFormulationEqualsDirectFormulation) {
  std::vector<Parameters<double>> cases;
  for (const std::string& file : DatasetFiles())
    cases.push_back(LoadParametersFile(file));
  cases.push_back(UnsymmetricVehicleWithDrag());
  for (const Parameters<double>& p : cases) {
    const StaticSolution<double> a = SolveStaticPaper(p);
    const StaticSolution<double> b = SolveStaticDirect(p);
    auto near = [](double x, double y) {
      EXPECT_NEAR(x, y, kFormulationTolerance * std::max(std::abs(x), 1e-9));
    };
    for (int i = 0; i < 4; ++i) {
      near(a.contact_force[i], b.contact_force[i]);
      near(a.rail_deflection[i], b.rail_deflection[i]);
      near(a.wheelset_displacement[i], b.wheelset_displacement[i]);
    }
    for (int i = 0; i < 6; ++i) near(a.body_points[i], b.body_points[i]);
    for (int j = 0; j < 2; ++j) {
      near(a.bogie_z0[j], b.bogie_z0[j]);
      EXPECT_NEAR(a.bogie_psi[j], b.bogie_psi[j], 1e-12);
    }
    near(a.carbody_z0, b.carbody_z0);
    EXPECT_NEAR(a.carbody_psi, b.carbody_psi, 1e-12);
  }
}

TEST(StaticSolution, RailDeflectionIsHetenyiSuperposition) {
  // v = 0, k = 0: each wheel deflects the rail by Hetenyi's closed form
  // (P beta / 2s) e^{-beta|x|} (cos beta x + sin beta|x|).
  Parameters<double> p = UnsymmetricVehicleWithDrag();
  p.v = 0;
  p.track.k = 0;
  const DerivedQuantities<double> d = Derive(p);
  const StaticSolution<double> sol = SolveStaticPaper(p);
  for (int i = 0; i < 4; ++i) {
    double expected = 0;
    for (int j = 0; j < 4; ++j) {
      const double x = std::abs(d.L[i] - d.L[j]) * d.beta;
      expected += sol.contact_force[j] * d.beta / (2 * p.track.s) *
                  std::exp(-x) * (std::cos(x) + std::sin(x));
    }
    EXPECT_NEAR(sol.rail_deflection[i], expected, kTolerance * expected);
  }
  // Symmetric vehicle: each wheelset carries a quarter of the weight.
  const Parameters<double> sym;
  const double W = Derive(sym).total_weight;
  for (double F : SolveStaticPaper(sym).contact_force)
    EXPECT_NEAR(F, W / 4, kTolerance * W);
}

TEST(StaticSolution, Erratum3ContactSitsAtVtPlusLi) {
  // Eq. (14) prints z(vt - L_i, t); eqs. (2), (3) load the rail at vt + L_i.
  // Only the latter closes the contact law F_i = sH (Z_i - z) for an
  // unsymmetric vehicle at speed.
  const Parameters<double> p = UnsymmetricVehicleWithDrag();
  const DerivedQuantities<double> d = Derive(p);
  const StaticSolution<double> sol = SolveStaticDirect(p);
  const TrackRoots<double> roots =
      SolveTrackRoots(p.track, p.v, Complex<double>(0.0));
  for (int i = 0; i < 4; ++i) {
    double at_plus = 0, at_minus = 0;
    for (int j = 0; j < 4; ++j) {
      at_plus += sol.contact_force[j] * Green(roots, d.L[i] - d.L[j]).re;
      at_minus += sol.contact_force[j] * Green(roots, -d.L[i] - d.L[j]).re;
    }
    const double F = sol.contact_force[i];
    EXPECT_NEAR(
        p.contact.sH * (sol.wheelset_displacement[i] - at_plus), F, 1e-9 * F);
    EXPECT_GT(
        std::abs(p.contact.sH * (sol.wheelset_displacement[i] - at_minus) - F),
        0.5 * F);
  }
}

TEST(StaticSolution, JetDerivativesMatchCentralDifferences) {
  using Jet = ceres::Jet<double, 3>;
  const Parameters<double> p0 = UnsymmetricVehicleWithDrag();
  Parameters<Jet> p = p0.Cast<Jet>();
  p.track.s.v[0] = 1.0;
  p.contact.sH.v[1] = 1.0;
  p.v.v[2] = 1.0;
  const StaticSolution<Jet> sol = SolveStaticPaper(p);
  const double steps[3] = {
      1e-4 * p0.track.s, 1e-4 * p0.contact.sH, 1e-4 * p0.v};
  for (int lane = 0; lane < 3; ++lane) {
    Parameters<double> plus = p0, minus = p0;
    double* fields_plus[3] = {&plus.track.s, &plus.contact.sH, &plus.v};
    double* fields_minus[3] = {&minus.track.s, &minus.contact.sH, &minus.v};
    *fields_plus[lane] += steps[lane];
    *fields_minus[lane] -= steps[lane];
    const StaticSolution<double> a = SolveStaticPaper(plus),
                                 b = SolveStaticPaper(minus);
    for (int i = 0; i < 4; ++i) {
      const double fd =
          (a.wheelset_displacement[i] - b.wheelset_displacement[i]) /
          (2 * steps[lane]);
      const double jet = sol.wheelset_displacement[i].v[lane];
      EXPECT_NEAR(jet, fd, 1e-6 * std::abs(fd) + 1e-18)
          << "lane " << lane << " wheel " << i;
      // Statically determinate: loads do not depend on the stiffnesses; they
      // depend on v only through the drag moments h a v^2.
      const double fd_force =
          (a.contact_force[i] - b.contact_force[i]) / (2 * steps[lane]);
      EXPECT_NEAR(sol.contact_force[i].v[lane],
                  fd_force,
                  1e-6 * std::abs(fd_force) + 1e-9);
      if (lane < 2) {
        EXPECT_NEAR(sol.contact_force[i].v[lane], 0.0, 1e-9);
      }
    }
  }
}

TEST(StaticSolution, RejectsUndampedTrackAtCriticalSpeed) {
  Parameters<double> p;
  p.track.k = 0;
  p.v = Derive(p).v_cr * 1.01;
  try {
    CheckStaticSolvable(p, "p.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/v");
    EXPECT_NE(std::string(e.what()).find("p.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("m/s"), std::string::npos);
  }
  p.v = Derive(p).v_cr;  // exactly critical: a double root on the axis
  EXPECT_THROW(CheckStaticSolvable(p, "p.json"), InputError);
  p.v = Derive(p).v_cr * 0.99;
  EXPECT_NO_THROW(CheckStaticSolvable(p, "p.json"));
  p.track.k = 1e4;
  p.v = Derive(p).v_cr * 1.5;
  EXPECT_NO_THROW(CheckStaticSolvable(p, "p.json"));
}

}  // namespace static_solution_test
}  // namespace railid
