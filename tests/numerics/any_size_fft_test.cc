// SPDX-License-Identifier: MIT
// AnySizeFft (numerics/any_size_fft.h) against the DFT summed directly in
// long double, for smooth, prime and mixed lengths, forward and inverse,
// real and complex; round trips, Parseval, and bit-for-bit agreement with
// Eigen's FFT where the plan delegates to it.
#include "railid/numerics/any_size_fft.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace railid {
namespace any_size_fft_test {

using Cx = std::complex<double>;
using LCx = std::complex<long double>;

const std::size_t kSizes[] = {
    1, 2, 3, 5, 7, 11, 97, 1009, 4096, 3 * 5 * 7 * 11, 16381, 3413, 2 * 3413};

// e^{sign 2 pi i m / n} for m < n in long double: the exact twiddles of the
// reference, indexed by j k mod n.
std::vector<LCx> Twiddles(std::size_t n, int sign) {
  const long double pi = std::acos(-1.0L);
  std::vector<LCx> w(n);
  for (std::size_t m = 0; m < n; ++m) {
    const long double a = sign * 2.0L * pi * m / n;
    w[m] = {std::cos(a), std::sin(a)};
  }
  return w;
}

// sum_j x[j] w[j k mod n] for the bin k.
LCx DirectBin(const std::vector<Cx>& x,
              const std::vector<LCx>& w,
              std::size_t k) {
  const std::size_t n = x.size();
  LCx sum = 0.0L;
  std::size_t jk = 0;
  for (std::size_t j = 0; j < n; ++j, jk = (jk + k) % n)
    sum += LCx(x[j].real(), x[j].imag()) * w[jk];
  return sum;
}

// All bins for small n, else the first and last few and a random sample
// (the full O(n^2) reference would take seconds at n = 16381).
std::vector<std::size_t> BinsToCheck(std::size_t bins, std::mt19937_64* rng) {
  std::vector<std::size_t> out;
  if (bins <= 1200) {
    for (std::size_t k = 0; k < bins; ++k) out.push_back(k);
    return out;
  }
  for (std::size_t k = 0; k < 8; ++k) out.push_back(k);
  for (std::size_t k = bins - 8; k < bins; ++k) out.push_back(k);
  std::uniform_int_distribution<std::size_t> pick(0, bins - 1);
  for (int q = 0; q < 48; ++q) out.push_back(pick(*rng));
  return out;
}

std::vector<double> RandomReal(std::size_t n, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = u(*rng);
  return x;
}

std::vector<Cx> RandomComplex(std::size_t n, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Cx> x(n);
  for (Cx& v : x) v = {u(*rng), u(*rng)};
  return x;
}

template <typename T>
double Rms(const std::vector<T>& x) {
  double s = 0.0;
  for (const T& v : x) s += std::norm(v);
  return std::sqrt(s / static_cast<double>(x.size()));
}

// |X - reference| / rms |reference| (rms |X| = ||x||_2 by Parseval).
double Relative(Cx got, LCx want, double norm) {
  return std::abs(LCx(got.real(), got.imag()) - want) / norm;
}

TEST(AnySizeFft, RealForwardMatchesTheDirectSum) {
  std::mt19937_64 rng(1);
  FftWorkspace workspace;
  for (std::size_t n : kSizes) {
    const std::vector<double> x = RandomReal(n, &rng);
    std::vector<Cx> X;
    workspace.Forward(x, &X);
    ASSERT_EQ(X.size(), n / 2 + 1);
    const std::vector<Cx> xc(x.begin(), x.end());
    const std::vector<LCx> w = Twiddles(n, -1);
    const double norm = Rms(x) * std::sqrt(static_cast<double>(n));
    double worst = 0.0;
    for (std::size_t k : BinsToCheck(X.size(), &rng))
      worst = std::max(worst, Relative(X[k], DirectBin(xc, w, k), norm));
    EXPECT_LE(worst, 1e-12) << "n = " << n;
  }
}

TEST(AnySizeFft, RealInverseMatchesTheDirectSum) {
  std::mt19937_64 rng(2);
  FftWorkspace workspace;
  for (std::size_t n : kSizes) {
    std::vector<Cx> half = RandomComplex(n / 2 + 1, &rng);
    // The full Hermitian spectrum the half one stands for: Im X[0] (and
    // Im X[n/2] for even n) drop out of a real signal.
    half[0].imag(0.0);
    if (n % 2 == 0) half[n / 2].imag(0.0);
    std::vector<Cx> full(n);
    for (std::size_t k = 0; k < n; ++k)
      full[k] = k <= n / 2 ? half[k] : std::conj(half[n - k]);
    std::vector<double> x;
    workspace.Inverse(half.data(), n, &x);
    ASSERT_EQ(x.size(), n);
    const std::vector<LCx> w = Twiddles(n, +1);
    const double norm = Rms(full) / std::sqrt(static_cast<double>(n));
    double worst = 0.0;
    for (std::size_t j : BinsToCheck(n, &rng)) {
      const LCx want = DirectBin(full, w, j) / static_cast<long double>(n);
      worst = std::max(worst, Relative(x[j], want, norm));
    }
    EXPECT_LE(worst, 1e-12) << "n = " << n;
  }
}

TEST(AnySizeFft, ComplexForwardAndInverseMatchTheDirectSum) {
  std::mt19937_64 rng(3);
  FftWorkspace workspace;
  for (std::size_t n : kSizes) {
    const std::vector<Cx> x = RandomComplex(n, &rng);
    std::vector<Cx> X, y;
    workspace.Forward(x, &X);
    workspace.Inverse(x, &y);
    const std::vector<LCx> forward = Twiddles(n, -1);
    const std::vector<LCx> inverse = Twiddles(n, +1);
    const double norm = Rms(x) * std::sqrt(static_cast<double>(n));
    const long double ln = static_cast<long double>(n);
    double worst_forward = 0.0, worst_inverse = 0.0;
    for (std::size_t k : BinsToCheck(n, &rng)) {
      worst_forward = std::max(worst_forward,
                               Relative(X[k], DirectBin(x, forward, k), norm));
      worst_inverse =
          std::max(worst_inverse,
                   Relative(y[k], DirectBin(x, inverse, k) / ln, norm / ln));
    }
    EXPECT_LE(worst_forward, 1e-12) << "n = " << n;
    EXPECT_LE(worst_inverse, 1e-12) << "n = " << n;
  }
}

// The chirp's phase pi k^2 / n is reduced mod 2 pi in integers; in floating
// point a large prime would lose digits in the last bins.
TEST(AnySizeFft, LargePrimeKeepsFullAccuracy) {
  std::mt19937_64 rng(4);
  const std::size_t n = 262111;
  const std::vector<double> x = RandomReal(n, &rng);
  FftWorkspace workspace;
  ASSERT_TRUE(workspace.Plan(n).bluestein());
  std::vector<Cx> X;
  workspace.Forward(x, &X);
  const std::vector<Cx> xc(x.begin(), x.end());
  const std::vector<LCx> w = Twiddles(n, -1);
  const double norm = Rms(x) * std::sqrt(static_cast<double>(n));
  double worst = 0.0;
  for (std::size_t k :
       {std::size_t{1}, std::size_t{777}, n / 3, n / 2 - 1, n / 2}) {
    worst = std::max(worst, Relative(X[k], DirectBin(xc, w, k), norm));
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(AnySizeFft, RoundTripAndParseval) {
  std::mt19937_64 rng(5);
  FftWorkspace workspace;
  for (std::size_t n : kSizes) {
    const std::vector<double> x = RandomReal(n, &rng);
    std::vector<Cx> X;
    std::vector<double> back;
    workspace.Forward(x, &X);
    workspace.Inverse(X.data(), n, &back);
    double worst = 0.0, energy = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      worst = std::max(worst, std::abs(back[j] - x[j]));
      energy += x[j] * x[j];
    }
    EXPECT_LE(worst, 1e-12 * Rms(x)) << "n = " << n;
    // sum |X_k|^2 over all n bins, each k in 1..(n-1)/2 twice.
    double spectral = std::norm(X[0]);
    for (std::size_t k = 1; k < X.size(); ++k)
      spectral += (2 * k == n ? 1.0 : 2.0) * std::norm(X[k]);
    EXPECT_NEAR(spectral / n, energy, 1e-12 * energy) << "n = " << n;
  }
}

// Two real signals in one complex transform: the same spectra as one by one
// (to round-off; bit for bit where the plan is Eigen's).
TEST(AnySizeFft, PairTransformMatchesSingleTransforms) {
  std::mt19937_64 rng(7);
  FftWorkspace workspace;
  for (std::size_t n : kSizes) {
    const std::vector<double> x = RandomReal(n, &rng);
    std::vector<double> y = RandomReal(n, &rng);
    for (double& v : y) v *= 1e-3;  // unequal scales: errors stay relative
    std::vector<Cx> X, Y, X1, Y1;
    workspace.Forward(x, y, &X, &Y);
    workspace.Forward(x, &X1);
    workspace.Forward(y, &Y1);
    ASSERT_EQ(X.size(), X1.size());
    ASSERT_EQ(Y.size(), Y1.size());
    if (!workspace.Plan(n).bluestein()) {
      EXPECT_EQ(X, X1) << n;
      EXPECT_EQ(Y, Y1) << n;
      continue;
    }
    // Round-off relative to the larger signal: y's spectrum shares x's error.
    const double norm = Rms(x) * std::sqrt(static_cast<double>(n));
    double worst = 0.0;
    for (std::size_t k = 0; k < X.size(); ++k) {
      worst = std::max(worst, std::abs(X[k] - X1[k]) / norm);
      worst = std::max(worst, std::abs(Y[k] - Y1[k]) / norm);
    }
    EXPECT_LE(worst, 1e-13) << n;
    EXPECT_DOUBLE_EQ(Y[0].imag(), 0.0) << n;
  }
}

TEST(AnySizeFft, SmoothLengthsAreEigensFftBitForBit) {
  std::mt19937_64 rng(6);
  for (std::size_t n : {std::size_t{4096},
                        std::size_t{3 * 5 * 7 * 11},
                        std::size_t{14},
                        std::size_t{16380}}) {
    const AnySizeFft plan(n);
    EXPECT_FALSE(plan.bluestein()) << n;
    const std::vector<double> x = RandomReal(n, &rng);
    Eigen::FFT<double> eigen;
    eigen.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    std::vector<Cx> want, got(n / 2 + 1);
    eigen.fwd(want, x);
    FftScratch scratch;
    plan.Forward(x.data(), got.data(), &scratch);
    EXPECT_EQ(got, want) << n;
    std::vector<double> back_want(n), back_got(n);
    eigen.inv(back_want.data(), want.data(), static_cast<Eigen::Index>(n));
    plan.Inverse(want.data(), back_got.data(), &scratch);
    EXPECT_EQ(back_got, back_want) << n;
  }
}

TEST(AnySizeFft, LargePrimeFactorsUseBluestein) {
  for (std::size_t n : {97, 1009, 3413, 16381}) {
    const AnySizeFft plan(n);
    EXPECT_TRUE(plan.bluestein()) << n;
    EXPECT_GE(plan.convolution_size(), 2 * n - 1);
    EXPECT_LE(LargestPrimeFactor(plan.convolution_size()), 5u);
  }
  EXPECT_EQ(AnySizeFft(16381).convolution_size(), 32768u);
}

TEST(AnySizeFft, WorkspaceKeepsItsPlans) {
  FftWorkspace workspace;
  const AnySizeFft* first = &workspace.Plan(16381);
  workspace.Plan(4096);
  EXPECT_EQ(&workspace.Plan(16381), first);
}

TEST(AnySizeFft, PrimeFactorsAndFiveSmoothSizes) {
  EXPECT_EQ(LargestPrimeFactor(1), 1u);
  EXPECT_EQ(LargestPrimeFactor(2), 2u);
  EXPECT_EQ(LargestPrimeFactor(16384), 2u);
  EXPECT_EQ(LargestPrimeFactor(16380), 13u);
  EXPECT_EQ(LargestPrimeFactor(16381), 16381u);
  EXPECT_EQ(LargestPrimeFactor(2 * 3413), 3413u);
  EXPECT_EQ(FiveSmoothSize(1), 1u);
  EXPECT_EQ(FiveSmoothSize(7), 8u);
  EXPECT_EQ(FiveSmoothSize(32761), 32768u);
  EXPECT_EQ(FiveSmoothSize(6825), 6912u);  // 2^8 3^3
}

}  // namespace any_size_fft_test
}  // namespace railid
