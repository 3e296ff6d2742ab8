// SPDX-License-Identifier: MIT
// Root labels by continuation (SolveTrackRootsContinued, PolishTrackRoots)
// against references it does not share code with: sign labels where they are
// correct, the closed form of B(0, w) for v = 0 with horizontal cuts, the
// Cauchy-Riemann equations by central differences, the paper's literal sign
// formula (G4) with P' from the polynomial, pinch points found by the test's
// own long-double Newton on P = P_lambda = 0, and central differences for the
// ceres::Jet derivatives. Parameters: root-finding notes sec. 1.
#include "railid/track/root_continuation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <random>
#include <sstream>
#include <vector>

#include "ceres/jet.h"
#include "railid/track/green_function.h"
#include "testing/track_fixtures.h"

namespace railid {
namespace root_continuation_test {

using Cx = std::complex<double>;
using CxL = std::complex<long double>;

// Analyticity by central differences with step kStep [1/s] (relative
// residual; truncation ~ (h / distance to the nearest singularity)^2).
constexpr double kStep = 1e-3;
constexpr double kCauchyRiemannTolerance = 1e-6;
// A jump of the sign-selected B, relative to |B| (O(1) in practice).
constexpr double kJumpThreshold = 1e-2;
// Cauchy-Riemann residual of a stencil that straddles a jump (O(1)).
constexpr double kNotAnalytic = 0.1;
// Second differences along a line of spacing h <= 0.05 s^-1, relative to
// max |B|: smooth ~ (h / distance to the nearest pinch point)^2, a jump O(1).
constexpr double kSmoothSecondDifference = 1e-5;
// Closed forms (relative).
constexpr double kClosedFormTolerance = 1e-12;
// Jet derivatives against central differences (relative).
constexpr double kDerivativeTolerance = 1e-7;

// ----------------------------------------------------------------------------
// Independent helpers (no library code).

using testing::FindBranchPoint;
using testing::NotesTrack;
using testing::OverdampedTrack;
using testing::RefinedBranchPoint;

double EI(const TrackParameters<double>& t) { return t.E * t.I; }
double RhoA(const TrackParameters<double>& t) { return t.rho * t.A; }
double Beta(const TrackParameters<double>& t) {
  return std::pow(t.s / (4.0 * EI(t)), 0.25);
}
double Abscissa(const TrackParameters<double>& t) {
  const double disc = t.k * t.k - 4.0 * RhoA(t) * t.s;
  return disc <= 0.0 ? -t.k / (2.0 * RhoA(t))
                     : (-t.k + std::sqrt(disc)) / (2.0 * RhoA(t));
}

/// Over-damped dispersion curve (G11): lambda = i kappa is a root at
/// w = w0(kappa) + i v kappa with the larger real w0.
Cx DispersionPoint(const TrackParameters<double>& t, double v, double kappa) {
  const double disc =
      t.k * t.k - 4.0 * RhoA(t) * (EI(t) * std::pow(kappa, 4) + t.s);
  return Cx((-t.k + std::sqrt(disc)) / (2.0 * RhoA(t)), v * kappa);
}

/// P'(lambda) = 4 EI lambda^3 + 2 rhoA v^2 lambda - v (k + 2 rhoA w).
Cx SymbolDerivative(const TrackParameters<double>& t, double v, Cx w, Cx l) {
  return 4.0 * EI(t) * l * l * l + 2.0 * RhoA(t) * v * v * l -
         v * (t.k + 2.0 * RhoA(t) * w);
}

/// The paper's formula (G4) taken literally at xi >= 0: the sum over the
/// roots with Re lambda < 0, however many there are.
Cx LiteralSignGreen(const TrackParameters<double>& t,
                    double v,
                    Cx w,
                    double xi) {
  const TrackRoots<double> r =
      SolveTrackRoots(t, v, Complex<double>(w.real(), w.imag()));
  Cx sum(0.0);
  for (const Complex<double>& root :
       {r.ahead[0], r.ahead[1], r.behind[0], r.behind[1]}) {
    const Cx l = ToStd(root);
    if (l.real() < 0.0) sum += std::exp(l * xi) / SymbolDerivative(t, v, w, l);
  }
  return sum;
}

Cx Continued(const TrackParameters<double>& t,
             double v,
             Cx w,
             double xi,
             bool* valid = nullptr) {
  const TrackRoots<double> r = SolveTrackRootsContinued(t, v, w);
  if (valid != nullptr) *valid = r.valid;
  return ToStd(Green(r, xi));
}

/// |dB/dx + i dB/dy| / |dB/dx| by central differences (zero if analytic).
template <typename F>
double CauchyRiemannResidual(const F& f, Cx w) {
  const Cx dx = (f(w + kStep) - f(w - kStep)) / (2.0 * kStep);
  const Cx dy = (f(w + Cx(0.0, kStep)) - f(w - Cx(0.0, kStep))) / (2.0 * kStep);
  return std::abs(dx + Cx(0.0, 1.0) * dy) / std::abs(dx);
}

/// max |f_{j+1} - 2 f_j + f_{j-1}| / max |f_j| along a segment.
template <typename F>
double MaxSecondDifference(const F& f, Cx from, Cx to, int n) {
  std::vector<Cx> values(n + 1);
  double size = 0.0;
  for (int j = 0; j <= n; ++j) {
    values[j] = f(from + (to - from) * (double(j) / n));
    size = std::max(size, std::abs(values[j]));
  }
  double worst = 0.0;
  for (int j = 1; j < n; ++j) {
    worst = std::max(worst,
                     std::abs(values[j + 1] - 2.0 * values[j] + values[j - 1]));
  }
  return worst / size;
}

bool SameSet(const std::array<Complex<double>, 2>& x,
             const std::array<Complex<double>, 2>& y) {
  const Cx x0 = ToStd(x[0]), x1 = ToStd(x[1]), y0 = ToStd(y[0]),
           y1 = ToStd(y[1]);
  return (x0 == y0 && x1 == y1) || (x0 == y1 && x1 == y0);
}

void RecordWorst(const char* key, double value) {
  std::ostringstream out;
  out.precision(3);
  out << std::scientific << value;
  ::testing::Test::RecordProperty(key, out.str());
}

// ----------------------------------------------------------------------------
// (1) Where sign labels are right, continuation reproduces them.

TEST(RootContinuation, EqualsSignLabelsRightOfTheAbscissa) {
  std::mt19937 generator(20240611);
  for (const TrackParameters<double>& t : {NotesTrack(), OverdampedTrack()}) {
    const double a = Abscissa(t);
    for (double v : {0.0, 50.0, 100.0, 600.0}) {
      std::uniform_real_distribution<double> re(a, 3000.0), im(-6000.0, 6000.0);
      for (int j = 0; j < 500; ++j) {
        const Cx w(re(generator), im(generator));
        const TrackRoots<double> sign =
            SolveTrackRoots(t, v, Complex<double>(w.real(), w.imag()));
        const TrackRoots<double> continued = SolveTrackRootsContinued(t, v, w);
        ASSERT_TRUE(sign.valid && continued.valid) << w;
        EXPECT_TRUE(SameSet(sign.ahead, continued.ahead))
            << "v = " << v << ", w = " << w;
        EXPECT_TRUE(SameSet(sign.behind, continued.behind)) << w;
      }
    }
  }
}

TEST(RootContinuation, EqualsSignLabelsOnTheAbscissaOffTheSpectrum) {
  // On Re w = abscissa the tracker is used. Under-damped, the spectrum covers
  // the line only for |Im w| >= min over kappa of v kappa + sqrt((EI kappa^4
  // + s)/rhoA - a^2) (G11); below, sign labels are the limit from the right.
  // Over-damped, it touches the line only at w = a.
  std::mt19937 generator(7);
  for (const TrackParameters<double>& t : {NotesTrack(), OverdampedTrack()}) {
    const double a = Abscissa(t);
    for (double v : {30.0, 100.0, 300.0}) {
      double threshold = 1e300;
      if (t.k * t.k < 4.0 * RhoA(t) * t.s) {
        for (int j = -4000; j <= 4000; ++j) {
          const double kappa = 1e-3 * j * Beta(t);
          threshold = std::min(
              threshold,
              std::abs(v * kappa +
                       std::sqrt((EI(t) * std::pow(kappa, 4) + t.s) / RhoA(t) -
                                 a * a)));
        }
      } else {
        threshold = 2000.0;
      }
      std::uniform_real_distribution<double> im(-0.9 * threshold,
                                                0.9 * threshold);
      for (int j = 0; j < 100; ++j) {
        const double y = im(generator);
        if (std::abs(y) < 1.0) continue;
        for (double re : {a, a + 1e-10 * std::abs(a)}) {
          const Cx w(re, y);
          const TrackRoots<double> sign =
              SolveTrackRoots(t, v, Complex<double>(w.real(), w.imag()));
          const TrackRoots<double> continued =
              SolveTrackRootsContinued(t, v, w);
          ASSERT_TRUE(sign.valid && continued.valid) << w;
          EXPECT_TRUE(SameSet(sign.ahead, continued.ahead))
              << "v = " << v << ", w = " << w;
          EXPECT_TRUE(SameSet(sign.behind, continued.behind)) << w;
        }
      }
    }
  }
}

// ----------------------------------------------------------------------------
// (2) Left of the abscissa: the continued B.

TEST(RootContinuation, StandingLoadMatchesHorizontalCutClosedForm) {
  // v = 0: B(0, w) = sqrt(2) / (4 EI m^3) with m^4 = r(w)/EI (notes 1.2),
  // r = rhoA (w' - i wd)(w' + i wd), w' = w + k/(2 rhoA), wd^2 = s/rhoA -
  // (k/2rhoA)^2. Continued along horizontal lines from the right,
  // m = (rhoA/EI)^(1/4) (w' - i wd)^(1/4) (w' + i wd)^(1/4) with principal
  // fourth roots: each factor's cut runs horizontally left from the pinch
  // point w' = +-i wd (all four roots meet at lambda = 0 there).
  const TrackParameters<double> t = NotesTrack();
  const double a = t.k / (2.0 * RhoA(t));
  const double wd = std::sqrt(t.s / RhoA(t) - a * a);
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> re(-3000.0, 2000.0),
      im(-4000.0, 4000.0);
  double worst = 0.0;
  int left = 0;
  for (int j = 0; j < 2000; ++j) {
    const Cx w(re(generator), im(generator));
    if (std::abs(std::abs(w.imag()) - wd) < 1.0 && w.real() < 1.0 - a) continue;
    const Cx shifted = w + a;
    const Cx m = std::pow(RhoA(t) / EI(t), 0.25) *
                 std::pow(shifted - Cx(0.0, wd), 0.25) *
                 std::pow(shifted + Cx(0.0, wd), 0.25);
    const Cx reference = std::sqrt(2.0) / (4.0 * EI(t) * m * m * m);
    bool valid = false;
    const Cx value = Continued(t, 0.0, w, 0.0, &valid);
    ASSERT_TRUE(valid) << w;
    const double error = std::abs(value - reference) / std::abs(reference);
    worst = std::max(worst, error);
    EXPECT_LE(error, kClosedFormTolerance) << w;
    if (w.real() < -a) ++left;
  }
  EXPECT_GT(left, 500);  // most points are left of the abscissa
  RecordWorst("max_relative_error", worst);
}

TEST(RootContinuation, AnalyticBetweenPinchAndAbscissaOverdamped) {
  // Over-damped (k^2 > 4 rhoA s): abscissa -20.507, rightmost pinch point
  // -41.746 +- 37.238 i at v = 100 (branch_points_test checks it). In between
  // the continued B satisfies Cauchy-Riemann everywhere, also on the
  // dispersion curve, where the literal sign formula (G4) jumps.
  const TrackParameters<double> t = OverdampedTrack();
  const double v = 100.0;
  const double a = Abscissa(t);
  std::vector<Cx> points;
  for (double re : {-38.0, -33.0, -29.0, -24.0, -21.0}) {
    for (double im :
         {-300.0, -120.0, -0.5, 0.0, 0.5, 30.0, 75.0, 200.0, 600.0}) {
      points.emplace_back(re, im);
    }
  }
  for (double kappa : {-0.55, -0.45, 0.3, 0.4, 0.5, 0.55}) {
    const Cx w = DispersionPoint(t, v, kappa);
    ASSERT_LT(w.real(), a);
    ASSERT_GT(w.real(), -41.0);
    points.push_back(w);
  }
  const double beta = Beta(t);
  double worst = 0.0;
  for (const Cx& w : points) {
    for (double xi : {0.0, 1.0 / beta, -1.0 / beta}) {
      auto continued = [&](Cx z) {
        bool valid = false;
        const Cx b = Continued(t, v, z, xi, &valid);
        EXPECT_TRUE(valid) << z;
        return b;
      };
      const double residual = CauchyRiemannResidual(continued, w);
      worst = std::max(worst, residual);
      EXPECT_LE(residual, kCauchyRiemannTolerance)
          << "w = " << w << ", xi = " << xi;
    }
  }
  RecordWorst("max_cauchy_riemann_residual", worst);

  // On the curve the literal sign formula is not analytic (the stencil
  // straddles its jump), and sign selection is not even 2 + 2 on one side.
  for (double kappa : {-0.45, 0.4, 0.5}) {
    const Cx w = DispersionPoint(t, v, kappa);
    auto sign = [&](Cx z) { return LiteralSignGreen(t, v, z, 0.0); };
    EXPECT_GT(CauchyRiemannResidual(sign, w), kNotAnalytic) << w;
    const Cx left = LiteralSignGreen(t, v, w - kStep, 0.0);
    const Cx right = LiteralSignGreen(t, v, w + kStep, 0.0);
    EXPECT_GT(std::abs(left - right), kJumpThreshold * std::abs(right)) << w;
    const Cx cleft = Continued(t, v, w - kStep, 0.0);
    const Cx cright = Continued(t, v, w + kStep, 0.0);
    EXPECT_LT(std::abs(cleft - cright), 1e-3 * std::abs(cright)) << w;
    EXPECT_FALSE(
        SolveTrackRoots(t, v, Complex<double>((w - kStep).real(), w.imag()))
            .valid &&
        SolveTrackRoots(t, v, Complex<double>((w + kStep).real(), w.imag()))
            .valid);
  }
}

TEST(RootContinuation, ContinuousAlongLinesCrossingTheDispersionCurve) {
  struct Line {
    TrackParameters<double> track;
    double v;
    Cx from, to;
    int n;  // samples
  };
  const TrackParameters<double> over = OverdampedTrack();
  const Cx crossing = DispersionPoint(over, 100.0, 0.45);
  const std::vector<Line> lines{
      // Over-damped: horizontal through the curve at kappa = 0.45, vertical
      // at Re w = -30 through both branches (Im w = +-51.3) and the real axis
      // (which passes the removable collision at w = +21.98 exactly).
      {over,
       100.0,
       Cx(-40.0, crossing.imag()),
       Cx(-21.0, crossing.imag()),
       2000},
      {over, 100.0, Cx(-30.0, -100.0), Cx(-30.0, 100.0), 10000},
      // Under-damped: horizontal through the spectrum line Re w = -k/(2 rhoA)
      // at Im w = 1500 (above every pinch point of v = 100).
      {NotesTrack(), 100.0, Cx(-500.0, 1500.0), Cx(-330.0, 1500.0), 4000},
  };
  for (const Line& line : lines) {
    auto continued = [&](Cx z) {
      bool valid = false;
      const Cx b = Continued(line.track, line.v, z, 0.0, &valid);
      EXPECT_TRUE(valid) << z;
      return b;
    };
    auto sign = [&](Cx z) {
      return LiteralSignGreen(line.track, line.v, z, 0.0);
    };
    const int n = line.n;
    const double smooth = MaxSecondDifference(continued, line.from, line.to, n);
    EXPECT_LE(smooth, kSmoothSecondDifference)
        << line.from << " -> " << line.to;
    EXPECT_GT(MaxSecondDifference(sign, line.from, line.to, n), kJumpThreshold)
        << line.from << " -> " << line.to;
  }
}

// ----------------------------------------------------------------------------
// (3) Pinch points: flagged on the path, cuts horizontal to the left.

TEST(RootContinuation, PinchPointOnThePathIsFlagged) {
  const TrackParameters<double> t = NotesTrack();
  // Notes 1.3 (v = 100): pinch points -414.594 + 1156.759 i (on the
  // abscissa) and -468.376 + 1250.442 i (behind the removable collision at
  // -360.812 + 1250.442 i on the same line); v = 0: -k/(2 rhoA) + i wd.
  const double a = t.k / (2.0 * RhoA(t));
  const double wd = std::sqrt(t.s / RhoA(t) - a * a);
  struct Pinch {
    double v;
    Cx w;
  };
  const std::vector<Pinch> pinches{
      {100.0, RefinedBranchPoint(t, 100.0, Cx(-414.594, 1156.759))},
      {100.0, RefinedBranchPoint(t, 100.0, Cx(-468.376, -1250.442))},
      {0.0, Cx(-a, wd)}};
  for (const Pinch& p : pinches) {
    for (double offset : {0.0, -1.0, -50.0, -1000.0}) {
      EXPECT_FALSE(SolveTrackRootsContinued(t, p.v, p.w + offset).valid)
          << "pinch " << p.w << " offset " << offset;
    }
    // Right of the pinch point: valid and continuous in Im w.
    const Cx right = p.w + 50.0;
    const Cx above = Continued(t, p.v, right + Cx(0.0, 1e-3), 0.0);
    const Cx below = Continued(t, p.v, right - Cx(0.0, 1e-3), 0.0);
    EXPECT_LT(std::abs(above - below), 1e-4 * std::abs(above)) << p.w;
    // Left of it the horizontal cut: the two sides differ by O(1), and a
    // point close to the cut gets the value of its own side.
    const Cx left = p.w - 50.0;
    const Cx upper = Continued(t, p.v, left + Cx(0.0, 1e-3), 0.0);
    const Cx lower = Continued(t, p.v, left - Cx(0.0, 1e-3), 0.0);
    EXPECT_GT(std::abs(upper - lower), 0.1 * std::abs(upper)) << p.w;
    for (double dy : {1e-8, 1e-6, 1e-4}) {
      bool valid_up = false, valid_down = false;
      const Cx up = Continued(t, p.v, left + Cx(0.0, dy), 0.0, &valid_up);
      const Cx down = Continued(t, p.v, left - Cx(0.0, dy), 0.0, &valid_down);
      if (dy >= 1e-6) {
        EXPECT_TRUE(valid_up && valid_down) << p.w << " dy " << dy;
      }
      if (valid_up) {
        EXPECT_LT(std::abs(up - upper), 1e-3 * std::abs(upper)) << dy;
      }
      if (valid_down) {
        EXPECT_LT(std::abs(down - lower), 1e-3 * std::abs(lower)) << dy;
      }
    }
  }
}

// ----------------------------------------------------------------------------
// (4) PolishTrackRoots: Jet derivatives of continued roots.

TEST(RootContinuation, PolishedJetDerivativesMatchCentralDifferences) {
  using Jet = ceres::Jet<double, 2>;  // lanes: Re w, Im w
  struct Case {
    TrackParameters<double> track;
    double v;
    Cx w;
  };
  const std::vector<Case> cases{
      {OverdampedTrack(),
       100.0,
       DispersionPoint(OverdampedTrack(), 100.0, 0.4)},
      {OverdampedTrack(), 100.0, Cx(-30.0, -75.0)},
      {NotesTrack(), 100.0, Cx(-600.0, 1500.0)},
      {NotesTrack(), 30.0, Cx(-1200.0, -300.0)}};
  const double h = 1e-4;
  for (const Case& c : cases) {
    const TrackRoots<double> labelled =
        SolveTrackRootsContinued(c.track, c.v, c.w);
    ASSERT_TRUE(labelled.valid);
    // Polishing in double keeps labels and values.
    const TrackRoots<double> polished = PolishTrackRoots(
        c.track, c.v, Complex<double>(c.w.real(), c.w.imag()), labelled);
    EXPECT_TRUE(polished.valid);
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(std::abs(ToStd(polished.ahead[j]) - ToStd(labelled.ahead[j])),
                1e-13 * std::abs(ToStd(labelled.ahead[j])));
      EXPECT_LE(std::abs(ToStd(polished.behind[j]) - ToStd(labelled.behind[j])),
                1e-13 * std::abs(ToStd(labelled.behind[j])));
    }
    TrackParameters<Jet> track;
    track.rho = Jet(c.track.rho);
    track.A = Jet(c.track.A);
    track.I = Jet(c.track.I);
    track.E = Jet(c.track.E);
    track.s = Jet(c.track.s);
    track.k = Jet(c.track.k);
    const Complex<Jet> w(Jet(c.w.real(), 0), Jet(c.w.imag(), 1));
    const TrackRoots<Jet> roots =
        PolishTrackRoots(track, Jet(c.v), w, labelled);
    for (double xi : {0.0, 0.7, -0.7}) {
      const Complex<Jet> b = Green(roots, Jet(xi));
      const Cx dx = (Continued(c.track, c.v, c.w + h, xi) -
                     Continued(c.track, c.v, c.w - h, xi)) /
                    (2.0 * h);
      const Cx dy = (Continued(c.track, c.v, c.w + Cx(0.0, h), xi) -
                     Continued(c.track, c.v, c.w - Cx(0.0, h), xi)) /
                    (2.0 * h);
      const Cx jet_dx(b.re.v[0], b.im.v[0]), jet_dy(b.re.v[1], b.im.v[1]);
      EXPECT_LE(std::abs(jet_dx - dx), kDerivativeTolerance * std::abs(dx))
          << c.w;
      EXPECT_LE(std::abs(jet_dy - dy), kDerivativeTolerance * std::abs(dy))
          << c.w;
      EXPECT_LE(std::abs(Cx(b.re.a, b.im.a) - Continued(c.track, c.v, c.w, xi)),
                1e-13 * std::abs(Cx(b.re.a, b.im.a)));
    }
  }
}

}  // namespace root_continuation_test
}  // namespace railid
