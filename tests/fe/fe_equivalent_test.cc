// SPDX-License-Identifier: MIT
// The continuous foundation equivalent to discrete rail seats: the static
// series stiffness by hand, the dynamic stiffness against a second
// formulation (the two-mass seat solved as a 2x2 linear system), and the
// weighted least-squares average.
#include "railid/fe/fe_equivalent.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace railid {
namespace fe_equivalent_test {

constexpr double kTwoPi = 6.283185307179586;
// Closed forms evaluated in a different order: rounding only.
constexpr double kRoundingTolerance = 1e-12;
// The static limit against K(w) at 1 mHz: O(w^2) terms are ~1e-9 there.
constexpr double kLowFrequencyTolerance = 1e-7;

TEST(FeEquivalent, StaticLimitIsTheSeriesStiffnessPerSpacing) {
  // Zhai's seat doubled (fe_support.h), a = 0.6 m, by hand:
  // 1/k = 1/1.3e8 + 1/2.755e8 + 1/1.55e8 = 1.77742e-8 m/N,
  // k = 5.62614e7 N/m, s_0 = k / 0.6 = 9.3769e7 N/m^2;
  // c = k^2 (1.5e5/1.3e8^2 + 1.176e5/2.755e8^2 + 6.23e4/1.55e8^2)
  //   = 3.16535e15 * 1.30182e-11 = 4.12071e4 N s/m, k_0 = 6.8679e4 N s/m^2.
  const RailSeatValues seat;
  const EquivalentSupport e = StaticEquivalentSupport(seat, 0.6);
  EXPECT_NEAR(e.s / 9.3769e7, 1.0, 1e-4);
  EXPECT_NEAR(e.k / 6.8679e4, 1.0, 1e-4);
  const EquivalentSupport low = EquivalentSupportAt(seat, 0.6, 1e-3);
  EXPECT_NEAR(low.s / e.s, 1.0, kLowFrequencyTolerance);
  EXPECT_NEAR(low.k / e.k, 1.0, kLowFrequencyTolerance);
  const EquivalentSupport zero = EquivalentSupportAt(seat, 0.6, 0.0);
  EXPECT_EQ(zero.s, e.s);
  EXPECT_EQ(zero.k, e.k);
}

// The seat as two masses under an imposed unit rail displacement:
//  sleeper:  -w^2 m_s y_s + z_p (y_s - 1) + z_b (y_s - y_b) = 0
//  ballast:  -w^2 m_b y_b + z_b (y_b - y_s) + z_f y_b = 0
// and K = z_p (1 - y_s), the force the pad puts on the rail.
std::complex<double> TwoMassSeat(const RailSeatValues& v, double f) {
  const double w = kTwoPi * f;
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> zp = v.pad_stiffness + i * w * v.pad_damping;
  const std::complex<double> zb =
      v.ballast_stiffness + i * w * v.ballast_damping;
  const std::complex<double> zf =
      v.subgrade_stiffness + i * w * v.subgrade_damping;
  Eigen::Matrix2cd a;
  a << -w * w * v.sleeper_mass + zp + zb, -zb, -zb,
      -w * w * v.ballast_mass + zb + zf;
  const Eigen::Vector2cd y = a.partialPivLu().solve(Eigen::Vector2cd(zp, 0.0));
  return zp * (1.0 - y(0));
}

TEST(FeEquivalent, DynamicStiffnessMatchesTheTwoMassSeatSolvedDirectly) {
  RailSeatValues seat;
  for (double f : {0.5, 10.0, 45.0, 55.0, 61.0, 100.0, 300.0, 800.0}) {
    const std::complex<double> k = RailSeatDynamicStiffness(seat, f);
    const std::complex<double> ref = TwoMassSeat(seat, f);
    EXPECT_NEAR(std::abs(k - ref) / std::abs(ref), 0.0, kRoundingTolerance)
        << f << " Hz";
    const EquivalentSupport e = EquivalentSupportAt(seat, 0.6, f);
    EXPECT_NEAR(e.s, ref.real() / 0.6, kRoundingTolerance * std::abs(ref));
    EXPECT_NEAR(
        e.k * kTwoPi * f * 0.6, ref.imag(), kRoundingTolerance * std::abs(ref));
  }
}

TEST(FeEquivalent, MasslessUndampedSeatIsTheStaticSpringAtEveryFrequency) {
  RailSeatValues seat;
  seat.sleeper_mass = seat.ballast_mass = 0.0;
  seat.pad_damping = seat.ballast_damping = seat.subgrade_damping = 0.0;
  const double s0 = StaticEquivalentSupport(seat, 0.6).s;
  for (double f : {1.0, 60.0, 700.0}) {
    const EquivalentSupport e = EquivalentSupportAt(seat, 0.6, f);
    EXPECT_NEAR(e.s / s0, 1.0, kRoundingTolerance);
    EXPECT_NEAR(e.k, 0.0, kRoundingTolerance * s0);
  }
}

TEST(FeEquivalent, WeightedAverageIsTheLeastSquaresConstantFoundation) {
  const RailSeatValues seat;
  // One weight: the value at that frequency.
  const EquivalentSupport one =
      WeightedEquivalentSupport(seat, 0.6, {0.0, 45.0}, {0.0, 2.0});
  const EquivalentSupport at = EquivalentSupportAt(seat, 0.6, 45.0);
  EXPECT_NEAR(one.s / at.s, 1.0, kRoundingTolerance);
  EXPECT_NEAR(one.k / at.k, 1.0, kRoundingTolerance);
  // Two weights: the normal equations of min sum w |Z - s - i w k|^2 solved
  // by hand from the two values.
  const std::vector<double> f{20.0, 80.0}, w{3.0, 1.0};
  const EquivalentSupport two = WeightedEquivalentSupport(seat, 0.6, f, w);
  const EquivalentSupport a = EquivalentSupportAt(seat, 0.6, f[0]);
  const EquivalentSupport b = EquivalentSupportAt(seat, 0.6, f[1]);
  EXPECT_NEAR(two.s / ((3.0 * a.s + b.s) / 4.0), 1.0, kRoundingTolerance);
  const double w0 = kTwoPi * f[0], w1 = kTwoPi * f[1];
  EXPECT_NEAR(two.k / ((3.0 * w0 * w0 * a.k + w1 * w1 * b.k) /
                       (3.0 * w0 * w0 + w1 * w1)),
              1.0,
              kRoundingTolerance);
}

}  // namespace fe_equivalent_test
}  // namespace railid
