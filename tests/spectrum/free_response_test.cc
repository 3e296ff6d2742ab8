// SPDX-License-Identifier: MIT
// The closed-form free response (paper sec. 3) against its own defining
// equations, checked independently: the initial conditions, the vehicle's
// Newton-Euler equations with finite-difference accelerations of the output,
// the contact law, and the track receptance at every modal term.
#include "railid/spectrum/free_response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "railid/io/params_json.h"
#include "railid/track/green_function.h"
#include "railid/vehicle/direct_vehicle.h"

namespace railid {
namespace free_response_test {

constexpr double kInitialTolerance = 1e-9;
constexpr double kResidualTolerance = 1e-7;  // relative to the force scale

Parameters<double> Manchester() {
  return LoadParametersFile(RAILID_SOURCE_DIR
                            "/datasets/params/manchester_ballasted.json");
}

InitialConditions Kick() {
  InitialConditions ic;
  ic.displacement(kWheelset1) = 1e-4;
  ic.displacement(kBogie1Z) = 2e-3;
  ic.displacement(kCarbodyZ) = 1e-2;
  ic.displacement(kCarbodyPsi) = 1e-4;
  ic.velocity(kBogie2Psi) = 1e-2;
  ic.velocity(kWheelset4) = -0.05;
  return ic;
}

TEST(FreeResponse, UsesTwentyModalTermsAndMatchesTheInitialConditions) {
  const Parameters<double> p = Manchester();
  const Spectrum spectrum = ComputeSpectrum(p);
  const InitialConditions ic = Kick();
  const FreeResponse r = ComputeFreeResponse(p, spectrum, ic, 0.5, 200.0);
  EXPECT_EQ(r.modal_terms, 20);
  EXPECT_LT(r.initial_condition_residual, kInitialTolerance);
  const StaticSolution<double> statics = SolveStaticPaper(p);
  const FreeState at0 = EvaluateFreeState(statics, r.terms, 0.0);
  const FreeState at_rest = EvaluateFreeState(statics, {}, 0.0);
  for (int d = 0; d < kVehicleDofs; ++d) {
    EXPECT_NEAR(
        at0.q(d) - at_rest.q(d), ic.displacement(d), kInitialTolerance * 1e-2)
        << d;
    EXPECT_NEAR(at0.dq(d), ic.velocity(d), kInitialTolerance * 1e-1) << d;
  }
  ASSERT_EQ(r.time.size(), 101u);
  EXPECT_DOUBLE_EQ(r.time.back(), 0.5);
}

TEST(FreeResponse, SatisfiesTheEquationsOfMotionAtSampledTimes) {
  const Parameters<double> p = Manchester();
  const FreeResponse r =
      ComputeFreeResponse(p, ComputeSpectrum(p), Kick(), 0.2, 100.0);
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  const StaticSolution<double> statics = SolveStaticPaper(p);
  const double scale = d.f.norm();
  for (double t : {0.0, 0.013, 0.05, 0.11, 0.2}) {
    const FreeState s = EvaluateFreeState(statics, r.terms, t);
    // Accelerations from central differences of q(t), not from the modes.
    const double h = 1e-5;
    const VehicleVector<double> ddq_fd =
        (EvaluateFreeState(statics, r.terms, t + h).q - 2 * s.q +
         EvaluateFreeState(statics, r.terms, t - h).q) /
        (h * h);
    EXPECT_LT((ddq_fd - s.ddq).norm(), 1e-4 * s.ddq.norm() + 1e-6)
        << "t = " << t;
    // M q'' + C q' + K q + E^T F = f (eqs. 3-7, contact forces pushing up).
    Eigen::Matrix<double, 4, 1> F;
    for (int i = 0; i < 4; ++i) F(i) = s.contact_force[i];
    const VehicleVector<double> residual =
        d.M * s.ddq + d.C * s.dq + d.K * s.q + d.E.transpose() * F - d.f;
    EXPECT_LT(residual.norm(), kResidualTolerance * scale) << "t = " << t;
    // Contact law F = sH (Z - z_rail) + kH (...)' with kH = 0 here.
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(F(i),
                  p.contact.sH * (s.q(i) - s.rail_deflection[i]),
                  kResidualTolerance * scale);
    }
  }
}

TEST(FreeResponse, EveryModalTermObeysTheTrackReceptance) {
  // z_rail = G(w) F for each term: the track equation (eq. 2) in the moving
  // frame, evaluated with the Green's function directly.
  const Parameters<double> p = Manchester();
  const FreeResponse r =
      ComputeFreeResponse(p, ComputeSpectrum(p), Kick(), 0.0, 1.0);
  const DerivedQuantities<double> derived = Derive(p);
  for (const ModalTerm& term : r.terms) {
    const TrackRoots<double> roots = SolveTrackRoots(
        p.track, p.v, Complex<double>(term.w.real(), term.w.imag()));
    ASSERT_TRUE(roots.valid);
    const auto G = ReceptanceMatrix(roots, derived.L);
    double size = 0;
    for (const auto& z : term.rail_deflection)
      size = std::max(size, std::abs(z));
    for (int i = 0; i < 4; ++i) {
      std::complex<double> z = 0;
      for (int j = 0; j < 4; ++j) z += ToStd(G[i][j]) * term.contact_force[j];
      EXPECT_LE(std::abs(z - term.rail_deflection[i]), 1e-7 * size) << term.w;
    }
  }
}

TEST(FreeResponse, RestingVehicleStaysInStaticEquilibrium) {
  const Parameters<double> p = Manchester();
  const FreeResponse r = ComputeFreeResponse(
      p, ComputeSpectrum(p), InitialConditions(), 0.1, 50.0);
  const StaticSolution<double> statics = SolveStaticPaper(p);
  for (const auto& F : r.contact_force) {
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(F[i], statics.contact_force[i], 1e-9 * F[i]);
  }
}

}  // namespace free_response_test
}  // namespace railid
