// SPDX-License-Identifier: MIT
// The band-limited reading of a sampled profile (band_limited_profile.h)
// against closed forms: a sampled harmonic is reproduced, value and slope,
// on an incommensurate grid more than a margin from the ends; the linear
// reading of the same samples passes the harmonic with the gain
// sinc^2(kappa dx / 2) (Oppenheim & Schafer, Discrete-Time Signal
// Processing, sec. 4.6.3); held positions take the interpolant at the hold.
#include "railid/irregularity/band_limited_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "railid/core/constants.h"
#include "railid/irregularity/irregularity.h"

namespace railid {
namespace band_limited_profile_test {

constexpr double kA = 1.3e-3, kLambda = 0.137, kPhi = 0.7;  // 0.73 Nyquist
constexpr double kKappa = 2.0 * kPi / kLambda;

SampledProfile Harmonic(double x_start, double dx, std::size_t n) {
  SampledProfile p{x_start, dx, {}, ProfileInterpolation::kBandLimited};
  for (std::size_t j = 0; j < n; ++j)
    p.values.push_back(kA * std::cos(kKappa * (x_start + j * dx) + kPhi));
  return p;
}

// The complex amplitude of r at kappa, Hann-weighted over the samples
// r[k] at x_a + k h: a / 1 for a pure harmonic up to O(1 / K^3) leakage.
std::complex<double> Amplitude(const std::vector<double>& r,
                               double x_a,
                               double h) {
  std::complex<double> sum = 0.0;
  double weight = 0.0;
  const double K = static_cast<double>(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double w = 1.0 - std::cos(2.0 * kPi * (k + 0.5) / K);
    sum += w * r[k] * std::polar(1.0, -(kKappa * (x_a + k * h) + kPhi));
    weight += w;
  }
  return 2.0 * sum / weight;
}

TEST(BandLimitedProfile, ReproducesASampledHarmonicAwayFromTheEnds) {
  const double dx = 0.05;
  const SampledProfile p = Harmonic(-3.1, dx, 6000);
  const BandLimitedProfile reading(p);
  const double margin = BandLimitedMargin(kProfilePassFraction) * dx;
  const double h = 0.0123456789;  // incommensurate with dx
  const double x_a = p.x_start + margin;
  const std::size_t K =
      static_cast<std::size_t>((p.x_end() - margin - x_a) / h);
  std::vector<double> r, slope;
  reading.Sample(x_a, h, K, p.x_start, p.x_end(), &r, &slope);
  double err = 0.0, err_slope = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    const double x = x_a + k * h;
    err = std::max(err, std::abs(r[k] - kA * std::cos(kKappa * x + kPhi)));
    err_slope = std::max(
        err_slope,
        std::abs(slope[k] + kA * kKappa * std::sin(kKappa * x + kPhi)));
  }
  EXPECT_LT(err, 1e-10 * kA);
  EXPECT_LT(err_slope, 1e-10 * kA * kKappa);
  // The single-point path agrees with the grid.
  double s1 = 0.0;
  EXPECT_NEAR(reading.Value(x_a + 77 * h, &s1), r[77], 1e-12 * kA);
  EXPECT_NEAR(s1, slope[77], 1e-12 * kA * kKappa);

  // Linear: the harmonic's amplitude times sinc^2(kappa dx / 2) = 0.638.
  std::vector<double> linear(K);
  for (std::size_t k = 0; k < K; ++k)
    linear[k] = EvaluateProfile(p, x_a + k * h);
  const double z = kKappa * dx / 2.0;
  const double sinc2 = std::pow(std::sin(z) / z, 2);
  EXPECT_NEAR(std::abs(Amplitude(linear, x_a, h)), kA * sinc2, 1e-4 * kA);
  EXPECT_NEAR(std::abs(Amplitude(r, x_a, h)), kA, 1e-9 * kA);
}

TEST(BandLimitedProfile, HeldPositionsTakeTheHoldValue) {
  const SampledProfile p = Harmonic(0.0, 0.05, 400);
  const BandLimitedProfile reading(p);
  const double x_lo = 3.01, x_hi = 12.34;
  std::vector<double> r, slope;
  reading.Sample(0.0, 0.02, 1000, x_lo, x_hi, &r, &slope);
  double s_lo = 0.0, s_hi = 0.0;
  const double r_lo = reading.Value(x_lo, &s_lo);
  const double r_hi = reading.Value(x_hi, &s_hi);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double x = 0.02 * k;
    if (x <= x_lo) {
      EXPECT_EQ(r[k], r_lo);
      EXPECT_EQ(slope[k], s_lo);
    } else if (x >= x_hi) {
      EXPECT_EQ(r[k], r_hi);
      EXPECT_EQ(slope[k], s_hi);
    } else {
      double s = 0.0;
      EXPECT_NEAR(r[k], reading.Value(x, &s), 1e-13);
      EXPECT_NEAR(slope[k], s, 1e-11);
    }
  }
  // At the profile's own ends the slope of a held input is 0.
  reading.Sample(-1.0, 0.02, 200, 0.0, p.x_end(), &r, &slope);
  EXPECT_EQ(slope[0], 0.0);
}

}  // namespace band_limited_profile_test
}  // namespace railid
