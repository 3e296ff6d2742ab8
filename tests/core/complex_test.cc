// SPDX-License-Identifier: MIT
// railid::Complex against std::complex<double>, and its Jet derivatives.
#include "railid/core/complex.h"

#include <gtest/gtest.h>

#include <complex>

#include "ceres/jet.h"

namespace railid {
namespace complex_test {

constexpr double kTolerance = 1e-15;

void ExpectNear(const Complex<double>& a, const std::complex<double>& b) {
  EXPECT_NEAR(a.re, b.real(), kTolerance * std::abs(b));
  EXPECT_NEAR(a.im, b.imag(), kTolerance * std::abs(b));
}

TEST(Complex, ArithmeticMatchesStdComplex) {
  const std::complex<double> a(1.5, -2.25), b(-0.75, 3.5);
  const Complex<double> x(1.5, -2.25), y(-0.75, 3.5);
  ExpectNear(x + y, a + b);
  ExpectNear(x - y, a - b);
  ExpectNear(x * y, a * b);
  ExpectNear(x / y, a / b);
  ExpectNear(-x, -a);
  ExpectNear(x * 2.5, a * 2.5);
  ExpectNear(x / 2.5, a / 2.5);
  ExpectNear(Exp(x), std::exp(a));
  ExpectNear(Conj(x), std::conj(a));
  EXPECT_NEAR(Abs(x), std::abs(a), kTolerance);
  EXPECT_NEAR(Abs2(x), std::norm(a), kTolerance);
  Complex<double> z = x;
  z *= y;
  z /= y;
  z += y;
  z -= y;
  ExpectNear(z, a);
}

TEST(Complex, JetDerivativeOfExpIsExp) {
  using Jet = ceres::Jet<double, 2>;
  // d/dre exp(z) = exp(z), d/dim exp(z) = i exp(z).
  const Complex<Jet> z(Jet(0.3, 0), Jet(-1.2, 1));
  const Complex<Jet> e = Exp(z);
  const std::complex<double> ref = std::exp(std::complex<double>(0.3, -1.2));
  EXPECT_NEAR(e.re.v[0], ref.real(), kTolerance);
  EXPECT_NEAR(e.im.v[0], ref.imag(), kTolerance);
  EXPECT_NEAR(e.re.v[1], -ref.imag(), kTolerance);
  EXPECT_NEAR(e.im.v[1], ref.real(), kTolerance);
  EXPECT_EQ(ToStd(e), ref);
}

}  // namespace complex_test
}  // namespace railid
