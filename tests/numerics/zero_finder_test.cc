// SPDX-License-Identifier: MIT
// The certified zero finder (numerics/zero_finder.h) on the test functions
// of root-finding.md sec. 6.1 with known zeros (cxroots' KVB examples, the
// annular combustion chamber, the cxroots issue-299 combustor), plus zeros
// on edges and cuts, close pairs, exact multiple zeros, tight clusters and
// a branch cut, which must never come back certified.
#include "railid/numerics/zero_finder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

#include "testing/analytic_functions.h"

namespace railid {
namespace zero_finder_test {

using Cx = std::complex<double>;
// Zeros against their reference values (relative to max(1, |w|)).
constexpr double kZeroTolerance = 1e-10;

using testing::FromRoots;
using testing::FromValue;

struct Expected {
  Cx w;
  int multiplicity;
};

// Certified, exactly the expected zeros with their multiplicities, each
// within `tolerance` relative.
void ExpectZeros(const ZeroFinderResult& r,
                 const std::vector<Expected>& expected,
                 double tolerance = kZeroTolerance) {
  int total = 0;
  for (const Expected& e : expected) total += e.multiplicity;
  EXPECT_TRUE(r.certified) << r.message;
  EXPECT_EQ(r.certified_count, total);
  EXPECT_EQ(r.found_count, total);
  ASSERT_EQ(r.zeros.size(), expected.size()) << r.message;
  for (const Expected& e : expected) {
    const FoundZero* nearest = &r.zeros[0];
    for (const FoundZero& z : r.zeros) {
      if (std::abs(z.w - e.w) < std::abs(nearest->w - e.w)) nearest = &z;
    }
    EXPECT_LE(std::abs(nearest->w - e.w),
              tolerance * std::max(1.0, std::abs(e.w)))
        << "expected " << e.w << ", found " << nearest->w;
    EXPECT_EQ(nearest->multiplicity, e.multiplicity) << "at " << e.w;
    EXPECT_FALSE(nearest->cluster);
    EXPECT_GE(nearest->w.real(), nearest->box.re_min);
    EXPECT_LE(nearest->w.real(), nearest->box.re_max);
  }
}

TEST(ZeroFinderTest, Poly1) {
  const auto f =
      FromValue([](Cx z) { return z * z * z * (z - 1.2) * (z - 1.2); },
                [](Cx z) {
                  return 3.0 * z * z * (z - 1.2) * (z - 1.2) +
                         2.0 * z * z * z * (z - 1.2);
                });
  ExpectZeros(FindZeros(f, {-2, 2, -2, 2}), {{0.0, 3}, {1.2, 2}});
}

TEST(ZeroFinderTest, Poly2FiveFoldZero) {
  const auto f = FromValue(
      [](Cx z) { return std::pow(z - 2.0, 2) * std::pow(z - 1.0, 5); },
      [](Cx z) {
        return 2.0 * (z - 2.0) * std::pow(z - 1.0, 5) +
               5.0 * std::pow(z - 2.0, 2) * std::pow(z - 1.0, 4);
      });
  ExpectZeros(FindZeros(f, {0.5, 2.5, -1, 1}), {{1.0, 5}, {2.0, 2}});
}

TEST(ZeroFinderTest, Kvb141) {
  const double e = 1e-2, r3 = std::sqrt(3.0);
  const auto f =
      FromValue([=](Cx z) { return (z - e) * (1.0 + (z - r3) * (z - r3)); },
                [=](Cx z) {
                  return 1.0 + (z - r3) * (z - r3) + (z - e) * 2.0 * (z - r3);
                });
  ExpectZeros(FindZeros(f, {-3, 3, -3, 3}),
              {{e, 1}, {Cx(r3, 1.0), 1}, {Cx(r3, -1.0), 1}});
}

AnalyticFunction Kvb142() {
  return FromValue(
      [](Cx z) { return std::exp(3.0 * z) + 2.0 * z * std::cos(z) - 1.0; },
      [](Cx z) {
        return 3.0 * std::exp(3.0 * z) + 2.0 * std::cos(z) -
               2.0 * z * std::sin(z);
      });
}

TEST(ZeroFinderTest, Kvb142And151) {
  const std::vector<Expected> zeros = {
      {0.0, 1},
      {-1.84423395326221337, 1},
      {Cx(0.53089493029293053, 1.33179187675112098), 1},
      {Cx(0.53089493029293053, -1.33179187675112098), 1}};
  ExpectZeros(FindZeros(Kvb142(), {-2, 2, -2, 2}), zeros);
  ExpectZeros(FindZeros(Kvb142(), {-2, 2, -2, 3}), zeros);
}

TEST(ZeroFinderTest, Kvb152DoubleZeroAtOrigin) {
  const auto f = FromValue(
      [](Cx z) {
        return z * z * (z - 1.0) * (z - 2.0) * (z - 3.0) * (z - 4.0) +
               z * std::sin(z);
      },
      [](Cx z) {
        return 2.0 * z *
                   (3.0 * std::pow(z, 4) - 25.0 * std::pow(z, 3) +
                    70.0 * z * z - 75.0 * z + 24.0) +
               std::sin(z) + z * std::cos(z);
      });
  ExpectZeros(FindZeros(f, {-0.5, 5.5, -0.5, 1.5}),
              {{0.0, 2},
               {1.18906588973011365517521756, 1},
               {1.72843498616506284043592924, 1},
               {3.01990732809571222812005354, 1},
               {4.03038191606046844562845941, 1}});
}

TEST(ZeroFinderTest, Kvb153TripleAndDoubleZeros) {
  const auto b = [](Cx z) {
    return std::exp(2.0 * z) * std::cos(z) + z * z * z - 1.0 - std::sin(z);
  };
  const auto db = [](Cx z) {
    return 2.0 * std::exp(2.0 * z) * std::cos(z) -
           std::exp(2.0 * z) * std::sin(z) + 3.0 * z * z - std::cos(z);
  };
  const auto f =
      FromValue([=](Cx z) { return std::pow(z * (z - 2.0), 2) * b(z); },
                [=](Cx z) {
                  return 2.0 * z * (z - 2.0) * (2.0 * z - 2.0) * b(z) +
                         std::pow(z * (z - 2.0), 2) * db(z);
                });
  ExpectZeros(
      FindZeros(f, {-1, 3, -1, 1}),
      {{0.0, 3},
       {2.0, 2},
       {1.66468286974551654134568653, 1},
       {Cx(-0.4607141197289707542294459477, 0.6254277693477682516688207854), 1},
       {Cx(-0.4607141197289707542294459477, -0.6254277693477682516688207854),
        1}});
}

AnalyticFunction Product1To10() {
  return FromValue(
      [](Cx z) {
        Cx p = 1.0;
        for (int k = 1; k <= 10; ++k) p *= z - double(k);
        return p;
      },
      [](Cx z) {
        Cx sum = 0.0;
        for (int m = 1; m <= 10; ++m) {
          Cx p = 1.0;
          for (int k = 1; k <= 10; ++k) {
            if (k != m) p *= z - double(k);
          }
          sum += p;
        }
        return sum;
      });
}

TEST(ZeroFinderTest, Kvb145TenZeros) {
  std::vector<Expected> zeros;
  for (int k = 1; k <= 10; ++k) zeros.push_back({double(k), 1});
  const ZeroFinderResult r = FindZeros(Product1To10(), {-1, 11, -1, 1});
  ExpectZeros(r, zeros);
  EXPECT_LT(r.evaluations, 2000);  // 940 when written; cxroots: 94k
}

TEST(ZeroFinderTest, AnnularCombustion24Zeros) {
  const double a = -0.19435, b = 1000.41, c = 522463.0, t = 0.005;
  const auto value = [=](Cx z) {
    return z * z + a * z + b * std::exp(-t * z) + c;
  };
  const auto f = FromValue(
      value, [=](Cx z) { return 2.0 * z + a - b * t * std::exp(-t * z); });
  const ZeroFinderResult r = FindZeros(f, {-15000, 5000, -15000, 15000});
  EXPECT_TRUE(r.certified) << r.message;
  EXPECT_EQ(r.certified_count, 24);
  EXPECT_EQ(r.found_count, 24);
  ASSERT_EQ(r.zeros.size(), 24u);
  for (const FoundZero& z : r.zeros) {
    EXPECT_EQ(z.multiplicity, 1);
    EXPECT_LT(z.newton_step, 1e-12 * std::abs(z.w)) << z.w;
    // Real coefficients: the zeros come in conjugate pairs.
    double nearest = 1e300;
    for (const FoundZero& y : r.zeros) {
      nearest = std::min(nearest, std::abs(y.w - std::conj(z.w)));
    }
    EXPECT_LT(nearest, 1e-9 * std::abs(z.w)) << z.w;
  }
}

TEST(ZeroFinderTest, Issue299CombustorCloseRoots) {
  // cxroots issue 299: 1D duct with a flame (l = 1, a = 0.25, b = 0.75,
  // T = 300 K / 1200 K, zeta = 2, n = 10, tau = 5 ms); cxroots < 2.1 merged
  // close zeros into "double" ones here.
  const double la = 0.25, lb = 0.75, zeta = 2.0, n = 10.0, tau = 0.005;
  const double c1 = std::sqrt(1.4 * 287.0 * 300.0);
  const double c2 = std::sqrt(1.4 * 287.0 * 1200.0);
  const Cx i(0.0, 1.0);
  const auto f = FromValue(
      [=](Cx w) {
        return zeta * std::cos(w * la / c1) * std::cos(w * lb / c2) -
               (1.0 + n * std::exp(i * w * tau)) * std::sin(w * la / c1) *
                   std::sin(w * lb / c2);
      },
      [=](Cx w) {
        const Cx sa = std::sin(w * la / c1), ca = std::cos(w * la / c1);
        const Cx sb = std::sin(w * lb / c2), cb = std::cos(w * lb / c2);
        const Cx e = n * std::exp(i * w * tau);
        return -zeta * (la / c1 * sa * cb + lb / c2 * ca * sb) -
               i * tau * e * sa * sb -
               (1.0 + e) * (la / c1 * ca * sb + lb / c2 * sa * cb);
      });
  const ZeroFinderResult r = FindZeros(f, {0, 5000, -500, 500});
  ExpectZeros(r,
              {{Cx(261.045540365941, -181.036716404397), 1},
               {Cx(904.889245400156, 343.599454434591), 1},
               {Cx(1880.005303030232, 388.327867463358), 1},
               {Cx(2801.720372617268, 150.680161943082), 1},
               {Cx(3112.682726748578, 47.264321292923), 1},
               {Cx(4362.901996620711, 0.0), 1},
               {Cx(4398.645160420987, 184.305444695056), 1}},
              // the reference values have 15-16 significant digits
              1e-13);
}

TEST(ZeroFinderTest, ZeroOnTheRegionBoundaryMovesTheEdgeOutward) {
  const auto f =
      FromRoots({{Cx(1.0, 0.0), 1}, {Cx(0.0, -0.5), 1}, {Cx(0.3, 0.4), 1}});
  const ZeroFinderResult r = FindZeros(f, {-1, 1, -1, 1});
  ExpectZeros(r, {{Cx(1.0, 0.0), 1}, {Cx(0.0, -0.5), 1}, {Cx(0.3, 0.4), 1}});
  EXPECT_GT(r.region.re_max, 1.0 + 0.01 * 2.0 - 1e-12);
  EXPECT_LT(r.region.re_max, 1.0 + 0.10 * 2.0);
  EXPECT_EQ(r.region.re_min, -1.0);
  EXPECT_EQ(r.region.im_min, -1.0);
}

TEST(ZeroFinderTest, ZeroOnTheFirstCutShiftsTheCut) {
  // The first split of [-2, 2]^2 is the vertical line at 0.5137 of the width.
  const double x = -2.0 + (0.5 + 0.0137) * 4.0;
  const std::vector<Expected> zeros = {{Cx(x, 0.3), 1},
                                       {Cx(-1.0, 1.0), 1},
                                       {Cx(-1.0, -1.0), 1},
                                       {Cx(1.5, 0.0), 1},
                                       {Cx(1.2, -1.1), 1}};
  std::vector<std::pair<Cx, int>> roots;
  for (const Expected& e : zeros) roots.emplace_back(e.w, e.multiplicity);
  ExpectZeros(FindZeros(FromRoots(roots), {-2, 2, -2, 2}), zeros);
}

TEST(ZeroFinderTest, ClosePairAndExactDoubleZero) {
  const Cx a(0.3, 0.2), b(-0.6, 0.1);
  ExpectZeros(
      FindZeros(FromRoots({{a, 1}, {a + 1e-6, 1}, {b, 1}}), {-1, 1, -1, 1}),
      {{a, 1}, {a + 1e-6, 1}, {b, 1}},
      1e-12);
  ExpectZeros(FindZeros(FromRoots({{a, 2}, {b, 1}}), {-1, 1, -1, 1}),
              {{a, 2}, {b, 1}},
              1e-12);
  // Symmetric inputs: an exact double zero on the symmetry axis.
  const auto symmetric = FromValue(
      [](Cx z) { return (z * z + 0.25) * (z * z + 0.25) * (z - 0.7); },
      [](Cx z) {
        return 4.0 * z * (z * z + 0.25) * (z - 0.7) +
               (z * z + 0.25) * (z * z + 0.25);
      });
  ExpectZeros(FindZeros(symmetric, {-1, 1, -1, 1}),
              {{Cx(0, 0.5), 2}, {Cx(0, -0.5), 2}, {0.7, 1}});
}

TEST(ZeroFinderTest, TightClusters) {
  // cxroots test_cluster.py; its 1e-5 case is an expected failure there.
  for (const double d : {1e-4, 1e-5}) {
    const std::vector<Cx> roots = {3, 3 + d, 3 + 2 * d, 8, 8 + 2 * d, Cx(8, d)};
    std::vector<std::pair<Cx, int>> factors;
    std::vector<Expected> zeros;
    for (const Cx& r : roots) {
      factors.emplace_back(r, 1);
      zeros.push_back({r, 1});
    }
    ExpectZeros(FindZeros(FromRoots(factors), {2, 9, -1, 1}), zeros);
  }
}

TEST(ZeroFinderTest, BranchCutIsNeverCertified) {
  const auto f = FromValue([](Cx z) { return std::sqrt(z - 0.3) - 0.5; },
                           [](Cx z) { return 0.5 / std::sqrt(z - 0.3); });
  for (const Rectangle& box :
       {Rectangle{-1, 1, -1, 1}, Rectangle{-1, 0, -1, 1}}) {
    const ZeroFinderResult r = FindZeros(f, box);
    EXPECT_FALSE(r.certified);
    EXPECT_EQ(r.certified_count, -1);
    EXPECT_NE(r.message.find("not analytic"), std::string::npos) << r.message;
  }
  // A finite cut [-0.3, 0.3] strictly inside: the boundary winding is a
  // valid 1 (the zero at -sqrt(0.13)), but the interior is not analytic.
  const auto finite_cut = FromValue(
      [](Cx z) { return std::sqrt(z - 0.3) * std::sqrt(z + 0.3) + 0.2; },
      [](Cx z) {
        const Cx s = std::sqrt(z - 0.3) * std::sqrt(z + 0.3);
        return z / s;
      });
  const ZeroFinderResult inside = FindZeros(finite_cut, {-1, 1, -1, 1});
  EXPECT_EQ(inside.certified_count, 1);
  EXPECT_FALSE(inside.certified) << inside.zeros.size() << " zeros";
}

TEST(ZeroFinderTest, NoZeros) {
  const ZeroFinderResult r = FindZeros(Product1To10(), {1.2, 1.8, -1, 1});
  EXPECT_TRUE(r.certified) << r.message;
  EXPECT_EQ(r.certified_count, 0);
  EXPECT_TRUE(r.zeros.empty());
}

TEST(ZeroFinderTest, BudgetExhaustedIsNotCertified) {
  ZeroFinderOptions options;
  options.max_evaluations = 300;
  const ZeroFinderResult r =
      FindZeros(Product1To10(), {-1, 11, -1, 1}, options);
  EXPECT_FALSE(r.certified);
  EXPECT_LE(r.evaluations, 300);
  EXPECT_FALSE(r.message.empty());
}

TEST(ZeroFinderTest, DeterministicAndThreadSafe) {
  const AnalyticFunction f = Kvb142();
  const ZeroFinderResult serial = FindZeros(f, {-2, 2, -2, 3});
  std::vector<ZeroFinderResult> parallel(4);
  std::vector<std::thread> threads;
  for (auto& result : parallel) {
    threads.emplace_back([&f, &result] {
      result = FindZeros(f, {-2, 2, -2, 3});
    });
  }
  for (auto& thread : threads) thread.join();
  for (const ZeroFinderResult& r : parallel) {
    EXPECT_EQ(r.evaluations, serial.evaluations);
    ASSERT_EQ(r.zeros.size(), serial.zeros.size());
    for (size_t k = 0; k < r.zeros.size(); ++k) {
      EXPECT_EQ(r.zeros[k].w, serial.zeros[k].w);
    }
  }
}

}  // namespace zero_finder_test
}  // namespace railid
