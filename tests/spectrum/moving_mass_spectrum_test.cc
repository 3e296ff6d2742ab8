// SPDX-License-Identifier: MIT
// The certified zero finder on the moving-mass characteristic function
// 1 + M w^2 B(0, w) (root-finding notes sec. 6.3): zeros at v = 0, 100 and
// 1200 m/s, and the D-decomposition stability boundary of a mass moving
// above the critical speed (Metrikine & Dieterman 1997; physics-references
// sec. 1.4 table), cross-checked by certified zero counts on both sides.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "railid/coupled/characteristic.h"
#include "railid/numerics/zero_finder.h"
#include "railid/track/green_function.h"
#include "testing/track_fixtures.h"

namespace railid {
namespace moving_mass_spectrum_test {

constexpr double kZeroTolerance = 1e-6;      // reference values have 9 digits
constexpr double kBoundaryTolerance = 0.01;  // issue: mu* to 1 %

TrackParameters<double> NotesTrack() { return testing::NotesTrack(); }

AnalyticFunction MovingMass(const TrackParameters<double>& track,
                            double v,
                            double M) {
  return [=](std::complex<double> w) {
    return EvaluateMovingMass(track, v, M, w);
  };
}

void ExpectZerosInclude(const ZeroFinderResult& r,
                        std::complex<double> expected) {
  bool found = false;
  for (const FoundZero& z : r.zeros) {
    if (std::abs(z.w - expected) <= kZeroTolerance * std::abs(expected))
      found = true;
  }
  EXPECT_TRUE(found) << "no zero near " << expected;
}

TEST(MovingMassSpectrum, ZerosAtRestAndAtSpeedAreCertified) {
  const TrackParameters<double> track = NotesTrack();
  // Right of the pinch abscissa -k/(2 rhoA) = -414.59 the zeros are unique.
  const Rectangle region{-400.0, 2000.0, -4000.0, 4000.0};
  const ZeroFinderResult at_rest =
      FindZeros(MovingMass(track, 0.0, 1500.0), region);
  EXPECT_TRUE(at_rest.certified) << at_rest.message;
  EXPECT_EQ(at_rest.certified_count, 2);
  ExpectZerosInclude(at_rest, {-17.313172, 301.454514});
  ExpectZerosInclude(at_rest, {-17.313172, -301.454514});
  const ZeroFinderResult at_100 =
      FindZeros(MovingMass(track, 100.0, 1500.0), region);
  EXPECT_TRUE(at_100.certified) << at_100.message;
  EXPECT_EQ(at_100.certified_count, 2);
  ExpectZerosInclude(at_100, {-17.606975346, 300.698753919});
}

TEST(MovingMassSpectrum, UnstableZerosAboveTheCriticalSpeed) {
  const TrackParameters<double> track = NotesTrack();
  const Rectangle right_half{0.0, 5000.0, -20000.0, 20000.0};
  const ZeroFinderResult r =
      FindZeros(MovingMass(track, 1200.0, 1500.0), right_half);
  EXPECT_TRUE(r.certified) << r.message;
  EXPECT_EQ(r.certified_count, 2);
  ExpectZerosInclude(r, {46.28368795, 498.89615294});
  ExpectZerosInclude(r, {46.28368795, -498.89615294});
  // Below v_cr = 916.7 m/s there is no unstable zero.
  for (double v : {100.0, 500.0, 800.0}) {
    const ZeroFinderResult stable =
        FindZeros(MovingMass(track, v, 1500.0), right_half);
    EXPECT_TRUE(stable.certified) << stable.message;
    EXPECT_EQ(stable.certified_count, 0) << "v = " << v;
  }
}

struct Boundary {
  double alpha, zeta, mu_star, omega_star;  // omega_star in units of omega_cr
};

TEST(MovingMassSpectrum, StabilityBoundaryMatchesDDecomposition) {
  // physics-references.md sec. 1.4: mu* = M beta / (2 rhoA) at the boundary.
  const Boundary table[] = {{1.2, 0.05, 6.291, 0.3477},
                            {1.5, 0.1, 1.603, 0.8910},
                            {2.0, 0.1, 0.4856, 1.8902}};
  for (const Boundary& b : table) {
    TrackParameters<double> track = NotesTrack();
    const double rhoA = track.rho * track.A, EI = track.E * track.I;
    track.k = b.zeta * 2 * std::sqrt(track.s * rhoA);
    const double v_cr = std::pow(4 * track.s * EI / (rhoA * rhoA), 0.25);
    const double v = b.alpha * v_cr;
    const double beta = std::pow(track.s / (4 * EI), 0.25);
    const double omega_cr = std::sqrt(track.s / rhoA);
    // D-decomposition: D(i Omega) = 1 - M Omega^2 B(0, i Omega) = 0 for real
    // Omega needs Im B = 0; the boundary is the smallest M = 1/(Omega^2 Re B)
    // over those Omega (scan, then bisect each sign change).
    auto b_at = [&](double omega) {
      return GreenAt(track, v, {0.0, omega}, 0.0);
    };
    double M_star = INFINITY, omega = 0;
    double prev = 0.02 * omega_cr;
    for (double next = prev * 1.01; next < 8 * omega_cr;
         prev = next, next *= 1.01) {
      if ((b_at(prev).imag() > 0) == (b_at(next).imag() > 0)) continue;
      double lo = prev, hi = next;
      for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((b_at(mid).imag() > 0) == (b_at(lo).imag() > 0) ? lo : hi) = mid;
      }
      const double root = 0.5 * (lo + hi);
      const double re = b_at(root).real();
      if (re > 0 && 1.0 / (root * root * re) < M_star) {
        M_star = 1.0 / (root * root * re);
        omega = root;
      }
    }
    ASSERT_TRUE(std::isfinite(M_star)) << "alpha " << b.alpha;
    const double mu_star = M_star * beta / (2 * rhoA);
    EXPECT_NEAR(mu_star, b.mu_star, kBoundaryTolerance * b.mu_star)
        << "alpha " << b.alpha;
    EXPECT_NEAR(
        omega / omega_cr, b.omega_star, kBoundaryTolerance * b.omega_star);
    // The certified count agrees: stable below M*, one unstable pair above.
    const Rectangle right_half{
        0.0, 20 * omega_cr, -40 * omega_cr, 40 * omega_cr};
    const ZeroFinderResult below =
        FindZeros(MovingMass(track, v, 0.85 * M_star), right_half);
    const ZeroFinderResult above =
        FindZeros(MovingMass(track, v, 1.2 * M_star), right_half);
    EXPECT_TRUE(below.certified && above.certified)
        << below.message << above.message;
    EXPECT_EQ(below.certified_count, 0) << "alpha " << b.alpha;
    EXPECT_EQ(above.certified_count, 2) << "alpha " << b.alpha;
  }
}

}  // namespace moving_mass_spectrum_test
}  // namespace railid
