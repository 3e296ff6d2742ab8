// SPDX-License-Identifier: MIT
// BandLimitedInterpolant (numerics/band_limited.h) against closed forms: a
// sequence that is one period of a trigonometric polynomial (no padding) is
// reproduced at any u, the Nyquist bin as a cosine; the chirp-z path
// against the direct sum; the decay of the rolled-off kernel.
#include "railid/numerics/band_limited.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "railid/core/constants.h"

namespace railid {
namespace band_limited_test {

TEST(BandLimitedInterpolant, PeriodicTrigonometricPolynomialIsExact) {
  // m = 240 (five-smooth), margin 0: the interpolant is the trigonometric
  // polynomial itself, Nyquist term cos(pi u) by the symmetric convention.
  const std::size_t m = 240;
  const auto f = [&](double u) {
    return 0.3 + std::cos(2.0 * kPi * 7.0 * u / m + 0.4) -
           0.2 * std::sin(2.0 * kPi * 113.0 * u / m) + 0.05 * std::cos(kPi * u);
  };
  const auto df = [&](double u) {
    return -2.0 * kPi * 7.0 / m * std::sin(2.0 * kPi * 7.0 * u / m + 0.4) -
           0.2 * 2.0 * kPi * 113.0 / m * std::cos(2.0 * kPi * 113.0 * u / m) -
           0.05 * kPi * std::sin(kPi * u);
  };
  std::vector<double> y(m);
  for (std::size_t j = 0; j < m; ++j) y[j] = f(static_cast<double>(j));
  const BandLimitedInterpolant s(y, 1.0, 0);
  ASSERT_EQ(s.period(), m);
  const std::size_t K = 1001;
  const double u0 = -17.3, step = 0.5772156649;
  std::vector<double> value(K), derivative(K);
  FftWorkspace fft;
  s.Evaluate(u0, step, K, value.data(), derivative.data(), &fft);
  for (std::size_t k = 0; k < K; ++k) {
    const double u = u0 + k * step;
    EXPECT_NEAR(value[k], f(u), 1e-12) << k;
    EXPECT_NEAR(derivative[k], df(u), 1e-11) << k;
  }
  // A few points take the direct sum: the same function.
  double v1 = 0.0, d1 = 0.0;
  s.Evaluate(u0 + 3 * step, step, 1, &v1, &d1, &fft);
  EXPECT_NEAR(v1, f(u0 + 3 * step), 1e-12);
  EXPECT_NEAR(d1, df(u0 + 3 * step), 1e-11);
}

TEST(BandLimitedInterpolant, RolledOffKernelDecaysWithinTheMargin) {
  // A unit impulse: its interpolant is the kernel. Beyond the margin it is
  // below 1e-13, so the zeros of the padding and the images of the period
  // do not reach a point more than a margin from the ends.
  const double pass = 0.9;
  const std::size_t margin = BandLimitedMargin(pass);
  std::vector<double> y(1, 1.0);
  const BandLimitedInterpolant s(y, pass, margin);
  const std::size_t K = 4 * margin;
  std::vector<double> value(K);
  s.Evaluate(0.0, 0.25, K, value.data(), nullptr, nullptr);
  EXPECT_NEAR(value[0], 1.0, 0.2);  // the kernel at 0 is the band's width
  double beyond = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    if (0.25 * k >= static_cast<double>(margin))
      beyond = std::max(beyond, std::abs(value[k]));
  }
  EXPECT_LT(beyond, 1e-13);
}

}  // namespace band_limited_test
}  // namespace railid
