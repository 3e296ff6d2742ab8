// SPDX-License-Identifier: MIT
// Branch points of B(xi, w) (DiscriminantCoefficients, FindBranchPoints,
// RightmostPinchAbscissa) against references this code did not produce: the
// tables of root-finding notes secs. 1.3 and 6.3 (two independent methods
// there), the test's own long-double Newton on P = P_lambda = 0 started from
// those rounded values, the discriminant formula evaluated directly and as
// the product of squared root differences, the v = 0 closed form, the
// symmetry of P about Re w = -k/(2 rhoA), sign labels where they are correct
// (Re w > abscissa) and the (w - w_b)^(-1/2) growth of B at a pinch point.
#include "railid/track/branch_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

#include "railid/track/green_function.h"
#include "railid/track/root_continuation.h"
#include "testing/track_fixtures.h"

namespace railid {
namespace branch_points_test {

using Cx = std::complex<double>;
using CxL = std::complex<long double>;

// Against the test's own long-double Newton refinement (relative to |w_b|).
constexpr double kRefinedTolerance = 1e-12;
// Against the printed notes values: 1e-6 relative, or half a unit of the
// last printed digit when that is coarser (v = 600: two decimals).
constexpr double kReferenceTolerance = 1e-6;
// Discriminant evaluations, relative to the sum of the term magnitudes.
constexpr double kDiscriminantTolerance = 1e-12;
// Symmetry and residuals (relative).
constexpr double kSymmetryTolerance = 1e-10;
constexpr double kResidualTolerance = 1e-13;
// |B| ratio at distances 1e-7 and 1e-5 (relative) from a pinch point: 10
// for (w - w_b)^(-1/2) up to O(sqrt(1e-5)) corrections.
constexpr double kGrowthTolerance = 0.02;

// ----------------------------------------------------------------------------
// Independent helpers (no library code).

using testing::NotesTrack;
using testing::OverdampedTrack;

double EI(const TrackParameters<double>& t) { return t.E * t.I; }
double RhoA(const TrackParameters<double>& t) { return t.rho * t.A; }

/// P, P_lambda and the sizes of their terms, in long double.
struct Symbol {
  CxL p, dp;
  long double p_size, dp_size;
};
Symbol EvaluateSymbol(const TrackParameters<double>& t,
                      double v,
                      Cx w_in,
                      Cx l_in) {
  const long double ei = EI(t), rhoa = RhoA(t), k = t.k, s = t.s, vv = v;
  const CxL w(w_in.real(), w_in.imag()), l(l_in.real(), l_in.imag());
  const long double al = std::abs(l), aw = std::abs(w);
  Symbol out;
  out.p = ei * l * l * l * l + rhoa * vv * vv * l * l -
          vv * (k + 2.0L * rhoa * w) * l + s + k * w + rhoa * w * w;
  out.dp = 4.0L * ei * l * l * l + 2.0L * rhoa * vv * vv * l -
           vv * (k + 2.0L * rhoa * w);
  out.p_size = ei * al * al * al * al + rhoa * vv * vv * al * al +
               vv * (k + 2.0L * rhoa * aw) * al + s + k * aw + rhoa * aw * aw;
  out.dp_size = 4.0L * ei * al * al * al + 2.0L * rhoa * vv * vv * al +
                vv * (k + 2.0L * rhoa * aw);
  return out;
}

Cx Refine(const TrackParameters<double>& t, double v, Cx rounded) {
  return testing::RefinedBranchPoint(t, v, rounded);
}

const BranchPoint* Nearest(const std::vector<BranchPoint>& points, Cx w) {
  const BranchPoint* best = nullptr;
  for (const BranchPoint& b : points) {
    if (best == nullptr || std::abs(b.w - w) < std::abs(best->w - w)) best = &b;
  }
  return best;
}

struct Reference {
  Cx w;                  // as printed in the notes
  double printed_digit;  // unit of the last printed digit
  BranchPoint::Kind kind;
};

/// Each reference (and its conjugate) is found: within the printed
/// precision, within kRefinedTolerance of the long-double refinement, with
/// the expected classification.
void ExpectReferences(const TrackParameters<double>& t,
                      double v,
                      const std::vector<Reference>& references) {
  const std::vector<BranchPoint> points = FindBranchPoints(t, v);
  ASSERT_EQ(points.size(), 6u);
  double worst_printed = 0.0, worst_refined = 0.0;
  for (const Reference& r : references) {
    for (const Cx w : {r.w, std::conj(r.w)}) {
      const BranchPoint* b = Nearest(points, w);
      const double printed =
          std::max(kReferenceTolerance * std::abs(w), 0.5 * r.printed_digit);
      EXPECT_LE(std::abs(b->w.real() - w.real()), printed)
          << "v = " << v << ", " << w;
      EXPECT_LE(std::abs(b->w.imag() - w.imag()), printed)
          << "v = " << v << ", " << w;
      const Cx refined = Refine(t, v, w);
      EXPECT_LE(std::abs(b->w - refined), kRefinedTolerance * std::abs(refined))
          << w;
      EXPECT_EQ(b->kind, r.kind) << "v = " << v << ", " << w;
      worst_printed = std::max(worst_printed, std::abs(b->w - w) / std::abs(w));
      worst_refined =
          std::max(worst_refined, std::abs(b->w - refined) / std::abs(refined));
    }
  }
  std::ostringstream out;
  out.precision(3);
  out << std::scientific << worst_printed << " / " << worst_refined;
  ::testing::Test::RecordProperty(
      "v" + std::to_string(int(v)) + "_printed_refined", out.str());
}

// ----------------------------------------------------------------------------
// (1) The discriminant polynomial.

TEST(BranchPoints, DiscriminantCoefficientsMatchTheDefinition) {
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> re(-3000.0, 1000.0),
      im(-3000.0, 3000.0);
  for (const TrackParameters<double>& t : {NotesTrack(), OverdampedTrack()}) {
    for (double v : {0.0, 30.0, 100.0, 600.0}) {
      const std::array<Cx, 7> d = DiscriminantCoefficients(t, v);
      const double lead = 256.0 * std::pow(RhoA(t) / EI(t), 3);
      EXPECT_NEAR(d[6].real(), lead, 1e-14 * lead);
      for (const Cx& c : d) EXPECT_EQ(c.imag(), 0.0);
      for (int j = 0; j < 20; ++j) {
        const Cx w(re(generator), im(generator));
        Cx poly(0.0);
        double poly_size = 0.0;
        for (int n = 6; n >= 0; --n) {
          poly = poly * w + d[n];
          poly_size = poly_size * std::abs(w) + std::abs(d[n]);
        }
        // Direct formula in p, q, r (notes 1.3), with its term sizes.
        const CxL p = RhoA(t) * v * v / EI(t);
        const CxL q = -(long double)v *
                      ((long double)t.k + 2.0L * RhoA(t) * CxL(w)) /
                      (long double)EI(t);
        const CxL r = ((long double)t.s + (long double)t.k * CxL(w) +
                       (long double)RhoA(t) * CxL(w) * CxL(w)) /
                      (long double)EI(t);
        const std::array<CxL, 6> terms{256.0L * r * r * r,
                                       -128.0L * p * p * r * r,
                                       144.0L * p * q * q * r,
                                       -27.0L * q * q * q * q,
                                       16.0L * p * p * p * p * r,
                                       -4.0L * p * p * p * q * q};
        CxL direct(0.0);
        long double size = 0.0;
        for (const CxL& term : terms) {
          direct += term;
          size += std::abs(term);
        }
        const Cx direct_d(static_cast<double>(direct.real()),
                          static_cast<double>(direct.imag()));
        EXPECT_LE(std::abs(poly - direct_d),
                  kDiscriminantTolerance * std::max<double>(size, poly_size))
            << "v = " << v << ", w = " << w;
        // Product of squared root differences, roots from SolveTrackRoots.
        const TrackRoots<double> roots =
            SolveTrackRoots(t, v, Complex<double>(w.real(), w.imag()));
        const std::array<Cx, 4> l{ToStd(roots.ahead[0]),
                                  ToStd(roots.ahead[1]),
                                  ToStd(roots.behind[0]),
                                  ToStd(roots.behind[1])};
        Cx product(1.0);
        double product_size = 1.0;
        for (int a = 0; a < 4; ++a) {
          for (int b = a + 1; b < 4; ++b) {
            product *= (l[a] - l[b]) * (l[a] - l[b]);
            product_size *= std::pow(std::abs(l[a]) + std::abs(l[b]), 2);
          }
        }
        EXPECT_LE(std::abs(product - poly),
                  1e-12 * std::max(product_size, poly_size))
            << w;
      }
    }
  }
}

// ----------------------------------------------------------------------------
// (2) Reference values.

TEST(BranchPoints, NotesTableAtV100) {
  // Notes 1.3: on-axis pair pinch, right pair removable, left pair pinch
  // (sign labels would call the left pair removable).
  ExpectReferences(NotesTrack(),
                   100.0,
                   {{Cx(-414.594, 1156.759), 1e-3, BranchPoint::kPinch},
                    {Cx(-360.812, 1250.442), 1e-3, BranchPoint::kRemovable},
                    {Cx(-468.376, 1250.442), 1e-3, BranchPoint::kPinch}});
  EXPECT_NEAR(RightmostPinchAbscissa(NotesTrack(), 100.0), -414.594, 5e-4);
}

TEST(BranchPoints, OnAxisPinchPairAtOtherSpeeds) {
  // Notes 6.3: -414.5937 +- 1206.7011 i (v = 30), 1061.1450 i (200),
  // 946.3608 i (300); same pattern as at v = 100, sigma_p = -k/(2 rhoA).
  const TrackParameters<double> t = NotesTrack();
  const double a = t.k / (2.0 * RhoA(t));
  const std::vector<std::pair<double, double>> cases{
      {30.0, 1206.7011}, {200.0, 1061.1450}, {300.0, 946.3608}};
  for (const auto& [v, im] : cases) {
    ExpectReferences(t, v, {{Cx(-414.5937, im), 1e-4, BranchPoint::kPinch}});
    const std::vector<BranchPoint> points = FindBranchPoints(t, v);
    int pinch = 0, removable = 0;
    for (const BranchPoint& b : points) {
      if (b.kind == BranchPoint::kPinch) ++pinch;
      if (b.kind == BranchPoint::kRemovable) {
        ++removable;
        EXPECT_GT(b.w.real(), -a);  // the right pair
      }
    }
    EXPECT_EQ(pinch, 4) << v;
    EXPECT_EQ(removable, 2) << v;
    EXPECT_NEAR(RightmostPinchAbscissa(t, v), -a, 1e-12 * a) << v;
  }
}

TEST(BranchPoints, SamePatternAtSmallSpeeds) {
  // As v -> 0 the six branch points close up in threes on the zeros of r
  // (v = 0: triple zeros); the v = 30 pattern
  // must persist by continuity in v: 4 pinch + 2 removable (right of the
  // line), the on-axis pair on Re w = -k/(2 rhoA) (symmetry).
  const TrackParameters<double> t = NotesTrack();
  const double a = t.k / (2.0 * RhoA(t));
  for (double v : {1e-3, 0.1, 1.0, 5.0}) {
    int pinch = 0, removable = 0;
    for (const BranchPoint& b : FindBranchPoints(t, v)) {
      if (b.kind == BranchPoint::kPinch) ++pinch;
      if (b.kind == BranchPoint::kRemovable) {
        ++removable;
        EXPECT_GT(b.w.real(), -a) << "v = " << v;
      }
    }
    EXPECT_EQ(pinch, 4) << v;
    EXPECT_EQ(removable, 2) << v;
    EXPECT_NEAR(RightmostPinchAbscissa(t, v), -a, 1e-12 * a) << v;
  }
}

TEST(BranchPoints, RemovablePairInTheRightHalfPlaneAtV600) {
  // Notes 1.3/6.3: pinch -414.59 +- 517.86 i and -984.48 +- 1567.95 i;
  // removable +155.29 +- 1567.95 i, in Re w > 0 (always non-pinch there).
  const TrackParameters<double> t = NotesTrack();
  const double v = 600.0;
  ExpectReferences(t,
                   v,
                   {{Cx(-414.59, 517.86), 1e-2, BranchPoint::kPinch},
                    {Cx(-984.48, 1567.95), 1e-2, BranchPoint::kPinch},
                    {Cx(155.29, 1567.95), 1e-2, BranchPoint::kRemovable}});
  // Independent of the classifier: right of the abscissa sign labels are
  // right, and the two roots meeting at +155.29 + 1567.95 i have the same
  // sign of Re lambda on both sides.
  const BranchPoint* b = Nearest(FindBranchPoints(t, v), Cx(155.29, 1567.95));
  for (double dy : {-1e-2, 1e-2}) {
    const Cx w = b->w + Cx(0.0, dy);
    const TrackRoots<double> r =
        SolveTrackRoots(t, v, Complex<double>(w.real(), w.imag()));
    ASSERT_TRUE(r.valid);
    std::array<std::pair<double, double>, 4> by_distance{
        std::make_pair(std::abs(ToStd(r.ahead[0]) - b->lambda), -1.0),
        std::make_pair(std::abs(ToStd(r.ahead[1]) - b->lambda), -1.0),
        std::make_pair(std::abs(ToStd(r.behind[0]) - b->lambda), 1.0),
        std::make_pair(std::abs(ToStd(r.behind[1]) - b->lambda), 1.0)};
    std::sort(by_distance.begin(), by_distance.end());
    EXPECT_EQ(by_distance[0].second, by_distance[1].second);
  }
  EXPECT_NEAR(RightmostPinchAbscissa(t, v), -t.k / (2.0 * RhoA(t)), 1e-9);
}

// ----------------------------------------------------------------------------
// (3) Structure.

TEST(BranchPoints, SymmetricAboutTheDampingLine) {
  // P depends on (w', lambda), w' = w + k/(2 rhoA), through a form invariant
  // under (w', lambda) -> (-w', -lambda) and conjugation (real parameters):
  // the set maps to itself under w -> -k/rhoA - conj(w), lambda -> -conj
  // lambda, and under w -> conj(w), lambda -> conj(lambda).
  for (const TrackParameters<double>& t : {NotesTrack(), OverdampedTrack()}) {
    const double shift = t.k / RhoA(t);
    for (double v : {30.0, 100.0, 200.0, 300.0, 600.0}) {
      const std::vector<BranchPoint> points = FindBranchPoints(t, v);
      for (const BranchPoint& b : points) {
        const double scale = std::max(std::abs(b.w), shift);
        const BranchPoint* mirror = Nearest(points, -shift - std::conj(b.w));
        EXPECT_LE(std::abs(mirror->w - (-shift - std::conj(b.w))),
                  kSymmetryTolerance * scale)
            << "v = " << v << ", " << b.w;
        EXPECT_LE(std::abs(mirror->lambda + std::conj(b.lambda)),
                  kSymmetryTolerance * std::abs(b.lambda));
        const BranchPoint* conjugate = Nearest(points, std::conj(b.w));
        EXPECT_LE(std::abs(conjugate->w - std::conj(b.w)),
                  kSymmetryTolerance * scale);
        EXPECT_LE(std::abs(conjugate->lambda - std::conj(b.lambda)),
                  kSymmetryTolerance * std::abs(b.lambda));
      }
    }
  }
}

TEST(BranchPoints, BranchPointsAreDoubleRoots) {
  for (const TrackParameters<double>& t : {NotesTrack(), OverdampedTrack()}) {
    for (double v : {0.0, 30.0, 100.0, 300.0, 600.0, 1200.0}) {
      const std::vector<BranchPoint> points = FindBranchPoints(t, v);
      ASSERT_EQ(points.size(), 6u);
      for (size_t i = 0; i < points.size(); ++i) {
        const Symbol p = EvaluateSymbol(t, v, points[i].w, points[i].lambda);
        EXPECT_LE(std::abs(p.p), kResidualTolerance * p.p_size)
            << "v = " << v << ", " << points[i].w;
        EXPECT_LE(std::abs(p.dp), kResidualTolerance * p.dp_size)
            << "v = " << v << ", " << points[i].w;
        if (v > 0.0) {  // six distinct (simple) branch points
          for (size_t j = 0; j < i; ++j) {
            EXPECT_GT(std::abs(points[i].w - points[j].w),
                      1e-6 * std::abs(points[i].w));
          }
        }
      }
    }
  }
}

TEST(BranchPoints, StandingLoadBranchPointsAreZerosOfTheFoundationSymbol) {
  // v = 0: Delta = 256 r^3; all four roots meet at lambda = 0 where
  // s + k w + rhoA w^2 = 0 (two ahead, two behind: pinch). Over-damped, the
  // larger real zero is the abscissa itself (B ~ (w - a)^(-3/4) there).
  for (const TrackParameters<double>& t : {NotesTrack(), OverdampedTrack()}) {
    const Cx disc = std::sqrt(Cx(t.k * t.k - 4.0 * RhoA(t) * t.s));
    const std::array<Cx, 2> zeros{(-t.k + disc) / (2.0 * RhoA(t)),
                                  (-t.k - disc) / (2.0 * RhoA(t))};
    const std::vector<BranchPoint> points = FindBranchPoints(t, 0.0);
    ASSERT_EQ(points.size(), 6u);
    for (const Cx& zero : zeros) {
      int count = 0;
      for (const BranchPoint& b : points) {
        if (std::abs(b.w - zero) <= 1e-12 * std::abs(zero)) {
          ++count;
          EXPECT_EQ(b.lambda, Cx(0.0));
          EXPECT_EQ(b.kind, BranchPoint::kPinch) << zero;
        }
      }
      EXPECT_EQ(count, 3) << zero;
    }
    EXPECT_NEAR(RightmostPinchAbscissa(t, 0.0),
                SignSelectionAbscissa(t),
                1e-12 * std::abs(SignSelectionAbscissa(t)));
  }
}

TEST(BranchPoints, OverdampedRightmostPinchIsLeftOfTheAbscissa) {
  // k^2 > 4 rhoA s: the real branch points (one of them in Re w > 0) are
  // removable, the complex pair nearest the abscissa is the rightmost pinch,
  // so sigma_p < abscissa and the continued B is analytic in between
  // (root_continuation_test checks Cauchy-Riemann there).
  const TrackParameters<double> t = OverdampedTrack();
  for (double v : {30.0, 100.0, 200.0}) {
    const std::vector<BranchPoint> points = FindBranchPoints(t, v);
    const double sigma = RightmostPinchAbscissa(t, v);
    EXPECT_LT(sigma, SignSelectionAbscissa(t)) << v;
    for (const BranchPoint& b : points) {
      if (std::abs(b.w.imag()) <= 1e-9 * std::abs(b.w)) {
        EXPECT_EQ(b.kind, BranchPoint::kRemovable) << b.w;
      }
      if (b.w.real() >= sigma) {
        EXPECT_NE(b.kind, BranchPoint::kDegenerate) << b.w;
      }
      if (b.w.real() > sigma) {
        EXPECT_EQ(b.kind, BranchPoint::kRemovable) << b.w;
      }
      if (b.w.real() > 0.0) {
        EXPECT_EQ(b.kind, BranchPoint::kRemovable) << b.w;
      }
    }
  }
  EXPECT_NEAR(RightmostPinchAbscissa(t, 100.0), -41.745694, 1e-5);
}

TEST(BranchPoints, PinchPointsAreSingularRemovableOnesAreNot) {
  // The continued B(0, w) approached horizontally from the right grows like
  // |w - w_b|^(-1/2) at a pinch point and stays bounded at a removable one.
  struct Case {
    TrackParameters<double> track;
    double v;
  };
  for (const Case& c : {Case{NotesTrack(), 100.0},
                        Case{NotesTrack(), 600.0},
                        Case{OverdampedTrack(), 100.0}}) {
    for (const BranchPoint& b : FindBranchPoints(c.track, c.v)) {
      if (b.kind == BranchPoint::kDegenerate) continue;
      const double scale = std::abs(b.w);
      const Cx near = ToStd(Green(
          SolveTrackRootsContinued(c.track, c.v, b.w + 1e-7 * scale), 0.0));
      const Cx far = ToStd(Green(
          SolveTrackRootsContinued(c.track, c.v, b.w + 1e-5 * scale), 0.0));
      const double ratio = std::abs(near) / std::abs(far);
      if (b.kind == BranchPoint::kPinch) {
        EXPECT_NEAR(ratio, 10.0, 10.0 * kGrowthTolerance)
            << "v = " << c.v << ", " << b.w;
      } else {
        EXPECT_NEAR(ratio, 1.0, kGrowthTolerance)
            << "v = " << c.v << ", " << b.w;
      }
    }
  }
}

}  // namespace branch_points_test
}  // namespace railid
