// SPDX-License-Identifier: MIT
// SolveQuartic against quartics built from known roots: the accuracy cases
// of Orellana and De Michele (ACM TOMS Alg. 1010, 2020, Table 1; root-finding
// notes sec. 6.2), a complex-coefficient case, random root sets (notes sec.
// 4.2 sets A and D) and near-double roots.
//
// Accuracy criterion. The coefficients handed to the solver are the rounded
// coefficients of prod (x - r_k), so even an exact solver is only as accurate
// as the roots are conditioned. For a given root r of multiplicity m
// (counting equal given roots) the perturbation bound is
//   delta(r) = (C eps M(r) / |prod_{r_k != r} (r - r_k)|)^(1/m),
//   M(r) = sum_n |c_n| |r|^n,
// (first order for m = 1: C eps M / |p'(r)|). Every found root must lie within
// max(kTightTolerance |r|, delta(r)) of its optimally matched given root; the
// well-conditioned cases must in addition reach kTightTolerance, and every
// case must have a backward error <= kBackwardTolerance.
#include "railid/track/quartic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace railid {
namespace quartic_test {

using Cx = std::complex<double>;
using CxL = std::complex<long double>;
using Roots = std::array<Cx, 4>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTightTolerance = 1e-13;     // relative root error
constexpr double kBackwardTolerance = 1e-14;  // max_j eta_j
constexpr double kConditionFactor = 4.0;      // C in delta(r)
constexpr double kMidpointTolerance = 1e-14;  // midpoint of a close pair

std::array<Cx, 5> CoefficientsFromRoots(const Roots& r) {
  std::array<CxL, 5> e{CxL(1.0L), CxL(0.0L), CxL(0.0L), CxL(0.0L), CxL(0.0L)};
  for (int j = 0; j < 4; ++j) {
    const CxL rj(r[j].real(), r[j].imag());
    for (int n = j + 1; n >= 1; --n) e[n] -= rj * e[n - 1];
  }
  std::array<Cx, 5> c;  // c[n] multiplies x^n: c[4 - n] = e[n]
  for (int n = 0; n <= 4; ++n) {
    c[4 - n] =
        Cx(static_cast<double>(e[n].real()), static_cast<double>(e[n].imag()));
  }
  return c;
}

double Magnitude(const std::array<Cx, 5>& c, const Cx& x) {
  long double sum = 0.0L;
  for (int n = 4; n >= 0; --n) sum = sum * std::abs(x) + std::abs(c[n]);
  return static_cast<double>(sum);
}

// delta(r_j) of the file comment, in long double.
double PerturbationBound(const std::array<Cx, 5>& c, const Roots& r, int j) {
  int multiplicity = 0;
  long double others = std::abs(CxL(c[4].real(), c[4].imag()));
  for (int k = 0; k < 4; ++k) {
    if (r[k] == r[j]) {
      ++multiplicity;
    } else {
      others *= std::abs(CxL(r[j].real(), r[j].imag()) -
                         CxL(r[k].real(), r[k].imag()));
    }
  }
  const long double ratio =
      kConditionFactor * kEps * Magnitude(c, r[j]) / others;
  return static_cast<double>(std::pow(ratio, 1.0L / multiplicity));
}

struct Match {
  std::array<int, 4> perm;  // found[perm[j]] is matched to given r[j]
  double max_relative = 0.0;
};

// Matching that minimises the largest relative error over the 24 orders.
Match BestMatch(const Roots& given, const Roots& found) {
  std::array<int, 4> perm{0, 1, 2, 3};
  Match best;
  best.max_relative = std::numeric_limits<double>::infinity();
  do {
    double worst = 0.0;
    for (int j = 0; j < 4; ++j) {
      const double scale = std::abs(given[j]) > 0.0 ? std::abs(given[j]) : 1.0;
      worst = std::max(worst, std::abs(found[perm[j]] - given[j]) / scale);
    }
    if (worst < best.max_relative) {
      best.max_relative = worst;
      best.perm = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

// Checks one quartic given by its roots; returns the max relative error.
double CheckRoots(const std::string& label,
                  const Roots& given,
                  bool well_conditioned,
                  const std::array<Cx, 5>& c) {
  const QuarticRoots found = SolveQuartic(c);
  const Match match = BestMatch(given, found.roots);
  EXPECT_LE(found.backward_error, kBackwardTolerance) << label;
  for (int j = 0; j < 4; ++j) {
    const Cx x = found.roots[match.perm[j]];
    const double scale = std::abs(given[j]) > 0.0 ? std::abs(given[j]) : 1.0;
    const double bound =
        std::max(kTightTolerance * scale, PerturbationBound(c, given, j));
    EXPECT_LE(std::abs(x - given[j]), bound)
        << label << ": root " << given[j] << " found as " << x;
  }
  if (well_conditioned) {
    EXPECT_LE(match.max_relative, kTightTolerance) << label;
  }
  return match.max_relative;
}

double CheckRoots(const std::string& label,
                  const Roots& given,
                  bool well_conditioned) {
  return CheckRoots(
      label, given, well_conditioned, CoefficientsFromRoots(given));
}

Roots Conjugates(Cx a, Cx b) { return {a, std::conj(a), b, std::conj(b)}; }

TEST(Quartic, OrellanaDeMicheleAccuracyCases) {
  const Cx i(0.0, 1.0);
  struct Case {
    int id;
    Roots roots;
    bool well_conditioned;
  };
  // Table 1 of Orellana & De Michele (2020); the near-multiple and multiple
  // root cases (2, 11, 12, 14, 15, 17, 19, 20, 21) are ill-conditioned: they
  // are held to the conditioning bound and the backward error only. So is
  // case 16: the imaginary parts +-1e7 of 1e16 +- 1e7 i enter the constant of
  // the quadratic factor as 1e14 next to 1e32, below one ulp (1.8e16), so the
  // rounded coefficients do not determine them to better than ~1e-8.
  // Case 22 has coefficients up to 1e307 and |x|^4 = 1e616 at its largest
  // root: the solver works on a scaled variable and takes the two roots
  // 1e-154 times smaller than the largest from the reversed quartic.
  const std::vector<Case> cases = {
      {1, {1e9, 1e6, 1e3, 1.0}, true},
      {2, {2.003, 2.002, 2.001, 2.0}, false},
      {3, {1e53, 1e50, 1e49, 1e47}, true},
      {4, {1e14, 2.0, 1.0, -1.0}, true},
      {5, {-2e7, 1e7, 1.0, -1.0}, true},
      {6, {1e7, -1e6, 1.0 + i, 1.0 - i}, true},
      {7, {-7.0, -4.0, -1e6 + 1e5 * i, -1e6 - 1e5 * i}, true},
      {8, {1e8, 11.0, 1e3 + i, 1e3 - i}, true},
      {9, Conjugates(1e7 + 1e6 * i, 1.0 + 2.0 * i), true},
      {10, Conjugates(1e4 + 3.0 * i, -7.0 + 1e3 * i), true},
      {11, Conjugates(1.001 + 4.998 * i, 1.000 + 5.001 * i), false},
      {12, Conjugates(1e3 + 3.0 * i, 1e3 + 1.0 * i), false},
      {13, Conjugates(2.0 + 1e4 * i, 1.0 + 1e3 * i), true},
      {14, {1000.0, 1000.0, 1000.0, 1000.0}, false},
      {15, {1000.0, 1000.0, 1000.0, std::ldexp(1.0, -48)}, false},
      {16, Conjugates(1e16 + 1e7 * i, 1.0 + 0.1 * i), false},
      {17, {10000.0, 10001.0, 10010.0, 10100.0}, false},
      {18, Conjugates(4e5 + 3e2 * i, 3e4 + 7e3 * i), true},
      {19, {1e44, 1e30, 1e30, 1.0}, false},
      {20, {1e14, 1e7, 1e7, 1.0}, false},
      {21, {1e15, 1e7, 1e7, 1.0}, false},
      {22, {1e154, 1e152, 10.0, 1.0}, true},
  };
  for (const Case& c : cases) {
    CheckRoots("case " + std::to_string(c.id), c.roots, c.well_conditioned);
  }
  // Case 24: x^4 - (1 + 1/S) x^3 + (1/S - S^2) x^2 + (S^2 + S) x - S, S = 1e30,
  // whose roots are S, -S, 1, 1/S (it factors as (x^2 - S^2)(x - 1)(x - 1/S)).
  const double S = 1e30;
  const std::array<Cx, 5> c24{Cx(-S),
                              Cx(S * S + S),
                              Cx(1.0 / S - S * S),
                              Cx(-(1.0 + 1.0 / S)),
                              Cx(1.0)};
  CheckRoots("case 24", {S, -S, 1.0, 1.0 / S}, true, c24);
}

// Roots of a quartic by Aberth iteration in long double (independent of the
// library), for case 23 whose roots are not given in closed form.
std::array<CxL, 4> AberthLongDouble(const std::array<Cx, 5>& c) {
  std::array<CxL, 5> a;
  for (int n = 0; n <= 4; ++n) {
    a[n] = CxL(c[n].real(), c[n].imag()) / CxL(c[4].real(), c[4].imag());
  }
  std::array<CxL, 4> z;
  for (int j = 0; j < 4; ++j) z[j] = std::polar(1.3L, 0.4L + 1.5707963L * j);
  for (int iter = 0; iter < 500; ++iter) {
    for (int j = 0; j < 4; ++j) {
      CxL p = 1.0L, dp = 0.0L;
      for (int n = 3; n >= 0; --n) {
        dp = dp * z[j] + p;
        p = p * z[j] + a[n];
      }
      const CxL newton = p / dp;
      CxL sum = 0.0L;
      for (int k = 0; k < 4; ++k) {
        if (k != j) sum += 1.0L / (z[j] - z[k]);
      }
      z[j] -= newton / (1.0L - newton * sum);
    }
  }
  return z;
}

TEST(Quartic, OrellanaDeMicheleCase23) {
  // x^4 + x^3 + x^2 + (3/8) x + 0.001: roots by long-double Aberth.
  const std::array<Cx, 5> c{Cx(0.001), Cx(0.375), Cx(1.0), Cx(1.0), Cx(1.0)};
  const std::array<CxL, 4> ref = AberthLongDouble(c);
  Roots given;
  for (int j = 0; j < 4; ++j) {
    given[j] = Cx(static_cast<double>(ref[j].real()),
                  static_cast<double>(ref[j].imag()));
  }
  CheckRoots("case 23", given, true, c);
}

TEST(Quartic, ComplexCoefficients) {
  const Cx i(0.0, 1.0);
  const Roots r{-1.0 + 0.1 * i, 2.0 - 0.001 * i, 10.0 + i, 1.0 + 10.0 * i};
  CheckRoots("complex coefficients", r, true);
  // Same roots, non-monic leading coefficient (the solver normalises).
  std::array<Cx, 5> c = CoefficientsFromRoots(r);
  const Cx lead(3.0, -2.0);
  for (Cx& cn : c) cn *= lead;
  CheckRoots("complex coefficients, c4 = 3 - 2i", r, true, c);
}

TEST(Quartic, DegenerateQuartics) {
  const QuarticRoots zero =
      SolveQuartic({Cx(0.0), Cx(0.0), Cx(0.0), Cx(0.0), Cx(2.0)});
  for (const Cx& x : zero.roots) EXPECT_EQ(x, Cx(0.0));
  // x^4 - 1 and x^4 + 4 (roots +-1 +- i): biquadratic, q = 0 in Ferrari.
  CheckRoots("x^4 - 1", {1.0, -1.0, Cx(0.0, 1.0), Cx(0.0, -1.0)}, true);
  CheckRoots("x^4 + 4", {Cx(1, 1), Cx(1, -1), Cx(-1, 1), Cx(-1, -1)}, true);
  // A zero root (c0 = 0).
  CheckRoots("zero root", {0.0, 1.0, Cx(2.0, 3.0), -4.0}, true);
}

TEST(Quartic, RandomRootsInUnitDisk) {
  // Notes sec. 4.2 set A: random roots with |z| <~ 1; a few sets have close
  // roots, so they are held to the conditioning bound only.
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    Roots r;  // uniform in the unit disk
    for (Cx& x : r) x = std::polar(std::sqrt(u(rng)), 2.0 * M_PI * u(rng));
    worst = std::max(worst,
                     CheckRoots("set A #" + std::to_string(trial), r, false));
  }
  EXPECT_LT(worst, 1e-8);  // sanity: nothing far off
}

TEST(Quartic, RandomSpreadMagnitudes) {
  // Notes sec. 4.2 set D: |z| log-uniform in [1e-6, 1e6], random phase; where
  // naive Ferrari fails catastrophically.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> logmag(-6.0, 6.0);
  std::uniform_real_distribution<double> phase(-M_PI, M_PI);
  for (int trial = 0; trial < 2000; ++trial) {
    Roots r;
    for (Cx& x : r) x = std::polar(std::pow(10.0, logmag(rng)), phase(rng));
    CheckRoots("set D #" + std::to_string(trial), r, false);
  }
}

TEST(Quartic, NearDoubleRoot) {
  // Notes sec. 4.2 set C: a pair a, a (1 + d) with d = 1e-2 ... 1e-9, plus two
  // well separated roots; Ferrari is not backward stable here, the fallback is.
  const Cx a(0.7, -1.3);
  for (int e = 2; e <= 9; ++e) {
    const double d = std::pow(10.0, -e);
    const Roots r{a, a * (1.0 + d), Cx(-2.0, 0.5), Cx(0.3, 3.0)};
    CheckRoots("near double, d = 1e-" + std::to_string(e), r, false);
    // The pair's midpoint (and sum, product) is well-conditioned although the
    // roots are not: it must come out to O(eps). B(xi, w) depends on a close
    // pair only through these (docs/green-function.md).
    const QuarticRoots found = SolveQuartic(CoefficientsFromRoots(r));
    const Match match = BestMatch(r, found.roots);
    const Cx mid =
        0.5 * (found.roots[match.perm[0]] + found.roots[match.perm[1]]);
    EXPECT_LE(std::abs(mid - 0.5 * (r[0] + r[1])),
              kMidpointTolerance * std::abs(a))
        << d;
  }
  // Exact double root.
  CheckRoots("double root", {a, a, Cx(-2.0, 0.5), Cx(0.3, 3.0)}, false);
}

TEST(Quartic, BoundDetectsAWrongRoot) {
  // The accuracy criterion itself must be able to fail: a root displaced by
  // 1e-10 relative in a well-conditioned case exceeds both bounds.
  const Roots r{1.0, -2.0, Cx(0.5, 1.5), Cx(3.0, -1.0)};
  const std::array<Cx, 5> c = CoefficientsFromRoots(r);
  const double delta = PerturbationBound(c, r, 0);
  EXPECT_LT(std::max(kTightTolerance, delta), 1e-10);
}

}  // namespace quartic_test
}  // namespace railid
