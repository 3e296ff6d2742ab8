// SPDX-License-Identifier: MIT
// Frequency responses to a harmonic rail irregularity, checked against the
// unscaled Newton-Euler equations, the Green's function evaluated directly,
// the contact law, the low-frequency limit and the P2 resonance of the
// certified spectrum.
#include "railid/response/frf.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>

#include "railid/io/params_json.h"
#include "railid/spectrum/spectrum.h"
#include "railid/track/green_function.h"
#include "testing/test_util.h"

namespace railid {
namespace frf_test {

constexpr double kEquationTolerance = 1e-9;  // relative residual

CoupledModel Manchester() {
  return BuildCoupledModel(LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json"));
}

TEST(FrequencyResponse, SatisfiesVehicleTrackAndContactEquations) {
  const CoupledModel model = Manchester();
  const Parameters<double>& p = model.params;
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  for (double f : {0.5, 3.0, 45.0, 700.0}) {
    const FrequencyResponse r = ComputeFrequencyResponse(model, f);
    ASSERT_TRUE(r.ok);
    const std::complex<double> w(0.0, 2 * M_PI * f);
    Eigen::Vector4cd F;
    for (int i = 0; i < 4; ++i) F(i) = r.contact_force[i];
    // (M w^2 + C w + K) q + E^T F = 0.
    const VehicleVector<std::complex<double>> residual =
        (d.M.cast<std::complex<double>>() * w * w +
         d.C.cast<std::complex<double>>() * w +
         d.K.cast<std::complex<double>>()) *
            r.coordinates +
        d.E.transpose().cast<std::complex<double>>() * F;
    EXPECT_LT(residual.norm(),
              kEquationTolerance * (d.K * r.coordinates.cwiseAbs()).norm())
        << f << " Hz";
    // Rail deflection = G(w) F with the Green's function evaluated directly.
    const TrackRoots<double> roots =
        SolveTrackRoots(p.track, p.v, Complex<double>(0.0, w.imag()));
    ASSERT_TRUE(roots.valid);
    const auto G = ReceptanceMatrix(roots, Derive(p).L);
    const double kappa = w.imag() / p.v;
    for (int i = 0; i < 4; ++i) {
      std::complex<double> z = 0;
      for (int j = 0; j < 4; ++j) z += ToStd(G[i][j]) * F(j);
      EXPECT_LE(std::abs(z - r.rail_deflection[i]),
                kEquationTolerance * std::abs(z) + 1e-15);
      // Contact law F = sH (Z - z - r), r_i = e^{i kappa L_i}.
      const std::complex<double> ri =
          std::exp(std::complex<double>(0, kappa * Derive(p).L[i]));
      EXPECT_LE(std::abs(p.contact.sH * (r.coordinates(i) - z - ri) - F(i)),
                kEquationTolerance * p.contact.sH);
    }
    EXPECT_LE(
        std::abs(r.carbody_acceleration - w * w * r.coordinates(kCarbodyZ)),
        1e-12 * std::abs(r.carbody_acceleration) + 1e-300);
  }
}

TEST(FrequencyResponse, VeryLongWavelengthsGiveNoDynamicForce) {
  // A wavelength much longer than the vehicle lifts everything rigidly:
  // the force is inertial, F ~ Omega^2.
  const CoupledModel model = Manchester();
  const double f1 = 0.002, f2 = 0.004;
  const double H1 =
      std::abs(ComputeFrequencyResponse(model, f1).contact_force[0]);
  const double H2 =
      std::abs(ComputeFrequencyResponse(model, f2).contact_force[0]);
  EXPECT_NEAR(H2 / H1, 4.0, 0.01);
  const double weight_per_wheelset = Derive(model.params).total_mass / 4;
  EXPECT_NEAR(H1, weight_per_wheelset * std::pow(2 * M_PI * f1, 2), 0.02 * H1);
}

TEST(FrequencyResponse, ContactForcePeaksAtTheWheelsetTrackModes) {
  const CoupledModel model = Manchester();
  double best_f = 0, best = 0;
  for (double f = 20; f <= 80; f += 0.25) {
    const double H =
        std::abs(ComputeFrequencyResponse(model, f).contact_force[0]);
    if (H > best) {
      best = H;
      best_f = f;
    }
  }
  // The certified spectrum puts the wheelset-track (P2) modes at 43.7 and
  // 45.3 Hz (docs/spectrum.md); the force peak sits among them.
  double lo = 1e9, hi = 0;
  for (const CoupledMode& m : ComputeSpectrum(model.params).modes) {
    if (m.name == "wheelset_bounce") {
      lo = std::min(lo, m.frequency_hz);
      hi = std::max(hi, m.frequency_hz);
    }
  }
  EXPECT_GE(best_f, lo - 3.0);
  EXPECT_LE(best_f, hi + 3.0);
}

TEST(FrequencyResponse, MatrixFormSuperposesToTheMovingIrregularity) {
  const CoupledModel model = Manchester();
  for (double f : {3.0, 45.0, 700.0}) {
    const Eigen::Matrix4cd H = ContactForceMatrix(model, f);
    const FrequencyResponse r = ComputeFrequencyResponse(model, f);
    const double kappa = 2 * M_PI * f / model.params.v;
    for (int i = 0; i < 4; ++i) {
      std::complex<double> sum = 0;
      for (int j = 0; j < 4; ++j)
        sum += H(i, j) * std::exp(std::complex<double>(0, kappa * model.L[j]));
      EXPECT_LE(std::abs(sum - r.contact_force[i]),
                1e-10 * std::abs(r.contact_force[i]));
    }
  }
}

// Symmetry and limit tests of the forced-response issue (test 2 and 4).
constexpr double kSymmetryTolerance = 1e-11;  // relative, rounding only

TEST(FrequencyResponse, CoincidentWheelsOfIdenticalWheelsetsHaveEqualForces) {
  // l1 = -l2, l3 = -l4, l5 = -l6 put all four contacts at x = 2 m (bogie
  // mass centres at 1 m): wheelsets 1<->2 and bogies 1<->2 are then
  // interchangeable, so all four transfers H_i must coincide.
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  p.vehicle.l = {1.0, -1.0, 1.0, -1.0, 2.0, -2.0};
  const CoupledModel model = BuildCoupledModel(p);
  for (int i = 0; i < 4; ++i) ASSERT_EQ(model.L[i], 2.0);
  for (double f : {1.0, 3.0, 45.0, 700.0}) {
    const FrequencyResponse r = ComputeFrequencyResponse(model, f);
    ASSERT_TRUE(r.ok);
    for (int i = 1; i < 4; ++i) {
      EXPECT_LE(std::abs(r.contact_force[i] - r.contact_force[0]),
                kSymmetryTolerance * std::abs(r.contact_force[0]))
          << "wheel " << i + 1 << " at " << f << " Hz";
    }
  }
}

// The vehicle turned round: wheelset i becomes 5 - i, bogies swap.
Parameters<double> Reversed(const Parameters<double>& p) {
  Parameters<double> q = p;
  const auto& a = p.vehicle;
  auto& b = q.vehicle;
  b.l = {a.l[3], a.l[2], a.l[1], a.l[0], a.l[5], a.l[4]};
  b.m = {a.m[3], a.m[2], a.m[1], a.m[0]};
  b.M = {a.M[1], a.M[0], a.M[2]};
  b.Theta = {a.Theta[1], a.Theta[0], a.Theta[2]};
  b.s = {a.s[3], a.s[2], a.s[1], a.s[0], a.s[5], a.s[4]};
  b.k = {a.k[3], a.k[2], a.k[1], a.k[0], a.k[5], a.k[4]};
  return q;
}

TEST(FrequencyResponse, ReversedVehicleMirrorsTheResponseOnAStandingTrack) {
  // At v = 0 the track is symmetric (B(xi) = B(-xi)), so turning an
  // unsymmetric vehicle round mirrors its contact-force matrix:
  // H'_ij = H_{5-i,5-j}. At speed the moving load breaks the mirror.
  Parameters<double> p = testing::UnsymmetricVehicle();
  for (double v : {0.0, 70.0}) {
    p.v = v;
    const CoupledModel forward = BuildCoupledModel(p);
    const CoupledModel reversed = BuildCoupledModel(Reversed(p));
    for (int i = 0; i < 4; ++i)
      ASSERT_NEAR(reversed.L[i], -forward.L[3 - i], 1e-12);
    double mismatch = 0.0;
    for (double f : {2.0, 9.0, 60.0, 400.0}) {
      const Eigen::Matrix4cd H = ContactForceMatrix(forward, f);
      const Eigen::Matrix4cd Hr = ContactForceMatrix(reversed, f);
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
          mismatch = std::max(
              mismatch,
              std::abs(Hr(i, j) - H(3 - i, 3 - j)) / H.cwiseAbs().maxCoeff());
        }
      }
    }
    if (v == 0.0) {
      EXPECT_LE(mismatch, kSymmetryTolerance);
    } else {
      EXPECT_GT(mismatch, 1e-4) << "speed should break the mirror symmetry";
    }
  }
}

TEST(FrequencyResponse, SlowSpeedTendsToTheQuasiStaticMovingLoadLimit) {
  // v -> 0 at a fixed wavelength: Omega = kappa v -> 0 and the system passes
  // through quasi-static states. A four-axle bogie vehicle is statically
  // determinate for vertical inputs, so the quasi-static motion q_qs is the
  // kinematic one (no suspension or contact force), and the leading force is
  // the static response to its inertia loads, F = Omega^2 F2 + o(Omega^2):
  //   S [q_qs; 0] = [0; r],  S [q2; F2] = [M q_qs; 0],
  //   S = [K  E^T; E  -(I / sH + G0)],
  // with Hetenyi's closed-form static receptance
  // G0_ij = beta / (2 s) e^{-beta|x|} (cos beta x + sin beta |x|),
  // x = L_i - L_j, and the vehicle's K and M: nothing of the moving Green's
  // function or the coupled block system.
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  const double wavelength = 7.3;
  const double kappa = 2 * M_PI / wavelength;
  const DirectVehicle<double> d = AssembleDirectVehicle(p);
  const std::array<double, 4> L = Derive(p).L;
  const double EI = p.track.E * p.track.I;
  const double beta = std::pow(p.track.s / (4 * EI), 0.25);
  using Cx = std::complex<double>;
  Eigen::Matrix<Cx, 14, 14> S;
  S.setZero();
  S.topLeftCorner<10, 10>() = d.K.cast<Cx>();
  S.topRightCorner<10, 4>() = d.E.transpose().cast<Cx>();
  S.bottomLeftCorner<4, 10>() = d.E.cast<Cx>();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double x = std::abs(L[i] - L[j]);
      S(10 + i, 10 + j) = -(beta / (2 * p.track.s)) * std::exp(-beta * x) *
                          (std::cos(beta * x) + std::sin(beta * x));
    }
    S(10 + i, 10 + i) -= 1.0 / p.contact.sH;
  }
  const Eigen::FullPivLU<Eigen::Matrix<Cx, 14, 14>> lu(S);
  Eigen::Matrix<Cx, 14, 1> rhs = Eigen::Matrix<Cx, 14, 1>::Zero();
  for (int i = 0; i < 4; ++i) rhs(10 + i) = std::exp(Cx(0, kappa * L[i]));
  const Eigen::Matrix<Cx, 14, 1> quasi_static = lu.solve(rhs);
  ASSERT_LT(quasi_static.tail<4>().norm(),
            1e-9 * p.contact.sH * quasi_static.head<10>().norm())
      << "a statically determinate vehicle: no quasi-static force";
  rhs.head<10>() = d.M.cast<Cx>() * quasi_static.head<10>();
  rhs.tail<4>().setZero();
  const Eigen::Matrix<Cx, 14, 1> second_order = lu.solve(rhs);
  double previous_error = 1e300;
  for (double v : {4.0, 1.0, 0.25}) {
    p.v = v;
    const double omega = kappa * v;
    const FrequencyResponse r =
        ComputeFrequencyResponse(BuildCoupledModel(p), v / wavelength);
    double error = 0.0;
    for (int i = 0; i < 4; ++i) {
      const Cx expected = omega * omega * second_order(10 + i);
      error = std::max(
          error, std::abs(r.contact_force[i] - expected) / std::abs(expected));
    }
    EXPECT_LT(error, previous_error) << "v = " << v;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 0.02) << "at v = 0.25 m/s, f = 0.034 Hz";
}

constexpr double kFrequencyDerivativeTolerance = 1e-6;  // of max |dH/df|

TEST(ContactForceMatrixWithDerivative, MatchesCentralDifferences) {
  const CoupledModel model = Manchester();
  for (double f : {0.7, 12.0, 45.0, 700.0}) {
    Eigen::Matrix4cd H, dH;
    ASSERT_TRUE(ContactForceMatrixWithDerivative(model, f, &H, &dH));
    const double h = 1e-5 * f;
    const Eigen::Matrix4cd numeric =
        (ContactForceMatrix(model, f + h) - ContactForceMatrix(model, f - h)) /
        (2 * h);
    EXPECT_LE((dH - numeric).cwiseAbs().maxCoeff(),
              kFrequencyDerivativeTolerance * numeric.cwiseAbs().maxCoeff())
        << f << " Hz";
    EXPECT_LE((H - ContactForceMatrix(model, f)).cwiseAbs().maxCoeff(),
              1e-14 * H.cwiseAbs().maxCoeff());
  }
}

}  // namespace frf_test
}  // namespace railid
