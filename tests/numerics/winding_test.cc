// SPDX-License-Identifier: MIT
// The phase-tracked winding number (numerics/winding.h) against exact zero
// counts: polynomials with known roots, the test functions of
// root-finding.md sec. 6.1, random boxes, zeros on and next to the contour,
// and non-analytic functions that must never give a count.
#include "railid/numerics/winding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include "testing/analytic_functions.h"

namespace railid {
namespace winding_test {

using Cx = std::complex<double>;

using testing::FromRoots;
using testing::FromValue;

AnalyticFunction Product1To10() {
  std::vector<std::pair<Cx, int>> roots;
  for (int k = 1; k <= 10; ++k) roots.emplace_back(k, 1);
  return FromRoots(roots);
}

TEST(WindingTest, Poly1CountsMultipleZeros) {
  // cxroots Poly1: z^3 (z - 1.2)^2 in [-2, 2]^2.
  const auto f =
      FromValue([](Cx z) { return z * z * z * (z - 1.2) * (z - 1.2); },
                [](Cx z) {
                  return 3.0 * z * z * (z - 1.2) * (z - 1.2) +
                         2.0 * z * z * z * (z - 1.2);
                });
  const WindingResult r = CountZeros(f, {-2, 2, -2, 2});
  ASSERT_EQ(r.status, WindingStatus::kOk) << r.message;
  EXPECT_EQ(r.count, 5);
  EXPECT_NEAR(r.raw_winding, 5.0, 1e-12);
  EXPECT_EQ(r.failed_edge, -1);
  EXPECT_LT(r.evaluations, 400);
  // The samples are a quadrature rule for the moments s_p = sum m_j w_j^p
  // (plain Simpson on the verified panels: ~1e-3).
  const std::vector<Cx> s = ContourMoments(r.samples, 0.0, 1.0, 3);
  EXPECT_NEAR(std::abs(s[0] - 5.0), 0.0, 1e-3);
  EXPECT_NEAR(std::abs(s[1] - 2.4), 0.0, 1e-3);
  EXPECT_NEAR(std::abs(s[2] - 2.88), 0.0, 1e-3);
  EXPECT_NEAR(std::abs(s[3] - 2.0 * 1.2 * 1.2 * 1.2), 0.0, 1e-3);
}

TEST(WindingTest, ZerosFromMoments) {
  // Power sums of 0.5, -0.25 + 0.5i, 0.1i (exact moments).
  const std::vector<Cx> zeros = {0.5, Cx(-0.25, 0.5), Cx(0.0, 0.1)};
  std::vector<Cx> s(4, 0.0);
  for (int p = 0; p < 4; ++p) {
    for (const Cx& z : zeros) s[p] += std::pow(z, p);
  }
  std::vector<Cx> found = ZerosFromMoments(s, 3);
  ASSERT_EQ(found.size(), 3u);
  for (const Cx& z : zeros) {
    double nearest = 1e300;
    for (const Cx& f : found) nearest = std::min(nearest, std::abs(f - z));
    EXPECT_LT(nearest, 1e-14) << z;
  }
}

TEST(WindingTest, TestFunctionCounts) {
  // KVB 1.5.1: e^{3z} + 2z cos z - 1 has 4 zeros in [-2, 2] x [-2, 3].
  const auto kvb151 = FromValue(
      [](Cx z) { return std::exp(3.0 * z) + 2.0 * z * std::cos(z) - 1.0; },
      [](Cx z) {
        return 3.0 * std::exp(3.0 * z) + 2.0 * std::cos(z) -
               2.0 * z * std::sin(z);
      });
  EXPECT_EQ(CountZeros(kvb151, {-2, 2, -2, 3}).count, 4);
  // KVB 1.5.2: 6 zeros (0 double) in [-0.5, 5.5] x [-0.5, 1.5].
  const auto kvb152 = FromValue(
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
  EXPECT_EQ(CountZeros(kvb152, {-0.5, 5.5, -0.5, 1.5}).count, 6);
  // KVB 1.4.5: 10 zeros in [-1, 11] x [-1, 1].
  const WindingResult r = CountZeros(Product1To10(), {-1, 11, -1, 1});
  EXPECT_EQ(r.count, 10);
  EXPECT_LT(r.evaluations, 800);
}

TEST(WindingTest, AnnularCombustionCount) {
  // Dellnitz-Schuetze-Zheng sec. 4.2: 24 zeros in [-15000, 5000] x
  // [-15000, 15000]; arg D turns by ~150 rad along the left edge alone.
  const double a = -0.19435, b = 1000.41, c = 522463.0, t = 0.005;
  const auto f =
      FromValue([=](Cx z) { return z * z + a * z + b * std::exp(-t * z) + c; },
                [=](Cx z) { return 2.0 * z + a - b * t * std::exp(-t * z); });
  const WindingResult r = CountZeros(f, {-15000, 5000, -15000, 15000});
  ASSERT_EQ(r.status, WindingStatus::kOk) << r.message;
  EXPECT_EQ(r.count, 24);
}

TEST(WindingTest, EntireFunctionWithoutZeros) {
  // e^{3z} turns ~30 rad along each vertical edge of [-5, 5]^2.
  const auto f = FromValue([](Cx z) { return std::exp(3.0 * z); },
                           [](Cx z) { return 3.0 * std::exp(3.0 * z); });
  const WindingResult r = CountZeros(f, {-5, 5, -5, 5});
  ASSERT_EQ(r.status, WindingStatus::kOk) << r.message;
  EXPECT_EQ(r.count, 0);
}

TEST(WindingTest, RandomBoxesMatchExactCounts) {
  // The certificate against brute force: 300 random boxes over the zeros
  // 1..10 and a close pair straddling Im w = 0.5.
  std::vector<std::pair<Cx, int>> roots;
  for (int k = 1; k <= 10; ++k) roots.emplace_back(Cx(k, 0.0), k % 3 + 1);
  roots.emplace_back(Cx(4.5, 0.5 + 1e-4), 1);
  roots.emplace_back(Cx(4.5, 0.5 - 1e-4), 1);
  const auto f = FromRoots(roots);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> x(-1.0, 12.0), y(-2.0, 2.0);
  WindingOptions coarse;
  coarse.min_steps_per_edge = 1;  // rely on the step control alone
  for (int trial = 0; trial < 300; ++trial) {
    double x0 = x(rng), x1 = x(rng), y0 = y(rng), y1 = y(rng);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    if (x1 - x0 < 1e-3 || y1 - y0 < 1e-3) continue;
    int expected = 0;
    for (const auto& [r, m] : roots) {
      if (r.real() > x0 && r.real() < x1 && r.imag() > y0 && r.imag() < y1) {
        expected += m;
      }
    }
    for (const WindingOptions& options : {WindingOptions(), coarse}) {
      const WindingResult result = CountZeros(f, {x0, x1, y0, y1}, options);
      ASSERT_EQ(result.status, WindingStatus::kOk)
          << result.message << " in trial " << trial;
      EXPECT_EQ(result.count, expected)
          << "box [" << x0 << ", " << x1 << "] x [" << y0 << ", " << y1 << "]";
    }
  }
}

TEST(WindingTest, ZeroPairHuggingTheContour) {
  // A double zero 1e-6 inside the bottom edge and a simple one 1e-6 outside
  // it: a step that jumps over them sees almost no change of |D| and a
  // small net phase; the step control and the midpoint check must not.
  const auto f =
      FromRoots({{Cx(0.3, -1.0 + 1e-6), 2}, {Cx(-0.4, -1.0 - 1e-6), 1}});
  WindingOptions coarse;
  coarse.min_steps_per_edge = 1;
  for (const WindingOptions& options : {WindingOptions(), coarse}) {
    const WindingResult r = CountZeros(f, {-1, 1, -1, 1}, options);
    ASSERT_EQ(r.status, WindingStatus::kOk) << r.message;
    EXPECT_EQ(r.count, 2);
  }
}

TEST(WindingTest, ZeroOnTheContourIsReported) {
  // Exactly on the right edge (hit by a sample) ...
  const WindingResult on =
      CountZeros(FromRoots({{Cx(1.0, 0.0), 1}}), {-1, 1, -1, 1});
  EXPECT_EQ(on.status, WindingStatus::kZeroNearContour);
  EXPECT_EQ(on.failed_edge, 1);
  // ... on the top edge between samples, and 1e-14 off the left edge.
  const WindingResult top =
      CountZeros(FromRoots({{Cx(0.1234, 1.0), 1}}), {-1, 1, -1, 1});
  EXPECT_EQ(top.status, WindingStatus::kZeroNearContour) << top.message;
  EXPECT_EQ(top.failed_edge, 2);
  EXPECT_NEAR(std::abs(top.failure_point - Cx(0.1234, 1.0)), 0.0, 1e-10);
  const WindingResult left =
      CountZeros(FromRoots({{Cx(-1.0 + 1e-14, 0.2), 2}}), {-1, 1, -1, 1});
  EXPECT_EQ(left.status, WindingStatus::kZeroNearContour) << left.message;
  EXPECT_EQ(left.failed_edge, 3);
}

TEST(WindingTest, BranchCutCrossingTheBoxIsNotAnalytic) {
  // sqrt(w - 0.3) - 0.5 on the principal branch: cut along (-inf, 0.3].
  const auto f = FromValue([](Cx z) { return std::sqrt(z - 0.3) - 0.5; },
                           [](Cx z) { return 0.5 / std::sqrt(z - 0.3); });
  for (const Rectangle& box : {Rectangle{-1, 1, -1, 1},
                               Rectangle{-1, 0, -1, 1},
                               Rectangle{-1, 0.6, -0.5, 0.7}}) {
    const WindingResult r = CountZeros(f, box);
    EXPECT_EQ(r.status, WindingStatus::kNotAnalytic)
        << "count " << r.count << " for box [" << box.re_min << ", "
        << box.re_max << "]";
    // Found where the cut crosses the first edge traced across it.
    EXPECT_NEAR(r.failure_point.imag(), 0.0, 0.01) << r.message;
    EXPECT_EQ(r.failed_edge, box.re_max < 0.3 ? 1 : 3);
  }
  // Away from the cut it is analytic, with its zero at 0.55.
  const WindingResult right = CountZeros(f, {0.4, 1, -1, 1});
  ASSERT_EQ(right.status, WindingStatus::kOk) << right.message;
  EXPECT_EQ(right.count, 1);
  // log w: a jump of 2 pi i in D itself (RootsAndPoles.jl issue 29).
  const auto log_w = FromValue([](Cx z) { return std::log(z) + 3.0; },
                               [](Cx z) { return 1.0 / z; });
  EXPECT_EQ(CountZeros(log_w, {-1, 1, -1, 1}).status,
            WindingStatus::kNotAnalytic);
}

TEST(WindingTest, FailedEvaluationIsNotAnalytic) {
  const AnalyticFunction f = [](Cx z) {
    AnalyticSample s;
    s.log_value = std::log(z);
    s.log_derivative = 1.0 / z;
    s.ok = z.real() < 0.5 || z.imag() < 0.0;  // undefined on part of the top
    return s;
  };
  const WindingResult r = CountZeros(f, {-1, 1, -1, 0.5});
  EXPECT_EQ(r.status, WindingStatus::kNotAnalytic);
  EXPECT_EQ(r.failed_edge, 2);
}

TEST(WindingTest, PoleGivesNegativeWinding) {
  // The winding counts zeros minus poles; the zero finder rejects < 0.
  const auto f = FromRoots({{Cx(0.2, 0.1), -1}});
  const WindingResult r = CountZeros(f, {-1, 1, -1, 1});
  ASSERT_EQ(r.status, WindingStatus::kOk);
  EXPECT_EQ(r.count, -1);
}

TEST(WindingTest, EvaluationBudget) {
  WindingOptions options;
  options.max_evaluations = 20;
  const WindingResult r = CountZeros(Product1To10(), {-1, 11, -1, 1}, options);
  EXPECT_EQ(r.status, WindingStatus::kBudgetExhausted);
  EXPECT_EQ(r.evaluations, 20);
}

TEST(WindingTest, TracesSplitWithoutChangingThePhase) {
  const auto f = Product1To10();
  WindingOptions options;
  internal::Tracer tracer(f, options);
  internal::ContourNode a, b;
  ASSERT_EQ(tracer.Evaluate(Cx(-1, -1), &a), WindingStatus::kOk);
  ASSERT_EQ(tracer.Evaluate(Cx(11, -1), &b), WindingStatus::kOk);
  internal::EdgeTrace trace, first, second;
  ASSERT_EQ(tracer.Trace(a, b, &trace), WindingStatus::kOk);
  // Panels: odd nodes are exact midpoints, the imaginary part stays exact.
  ASSERT_EQ(trace.nodes.size() % 2, 1u);
  for (size_t k = 1; k < trace.nodes.size(); k += 2) {
    EXPECT_EQ(trace.nodes[k].w,
              0.5 * (trace.nodes[k - 1].w + trace.nodes[k + 1].w));
  }
  for (const auto& node : trace.nodes) EXPECT_EQ(node.w.imag(), -1.0);
  ASSERT_EQ(tracer.Split(trace, Cx(5.137, -1), &first, &second),
            WindingStatus::kOk);
  EXPECT_EQ(first.nodes.back().w, Cx(5.137, -1));
  EXPECT_EQ(second.nodes.front().w, Cx(5.137, -1));
  EXPECT_NEAR(first.Phase() + second.Phase(), trace.Phase(), 1e-12);
  EXPECT_NEAR(trace.Reversed().Phase(), -trace.Phase(), 1e-12);
}

}  // namespace winding_test
}  // namespace railid
