// SPDX-License-Identifier: MIT
// The moving-load Green's function B(xi, w) (paper sec. 3) against
// references it does not share code with: Hetenyi's static closed form
// (1946), the Kenney/Fryba undamped moving-load closed form and the tables of
// physics-references.md secs. 1.2 and 1.5, an independent adaptive
// Gauss-Kronrod evaluation of the Fourier integral, a long-double contour
// integral for the divided differences, finite differences of B for the ODE
// and for ceres::Jet derivatives, and the residue identities.
#include "railid/track/green_function.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ceres/jet.h"
#include "railid/core/check.h"
#include "testing/gauss_kronrod.h"
#include "testing/track_fixtures.h"

namespace railid {
namespace green_function_test {

using Cx = std::complex<double>;
using CxL = std::complex<long double>;

constexpr double kPi = 3.14159265358979323846;
// Closed forms and residue identities (relative).
constexpr double kTightTolerance = 1e-12;
// Kenney's undamped closed form, in units of the static deflection.
constexpr double kClosedFormTolerance = 1e-10;
// Against the numerical Fourier integral (relative; the quadrature itself is
// good to ~1e-12).
constexpr double kFourierTolerance = 1e-9;
// The 4-digit tables of physics-references.md 1.2 (rounding 5e-5).
constexpr double kTableTolerance = 1e-4;
// The 6-digit receptance table of physics-references.md 1.5 (rounding 5e-7).
constexpr double kReceptanceTolerance = 2e-6;
// Jet derivatives against central differences with step 1e-5 (relative).
constexpr double kDerivativeTolerance = 1e-7;
// Residual of the ODE with O(h^4) difference stencils, h = 0.04 / beta.
constexpr double kOdeTolerance = 1e-6;
// Close-root sums against the contour integral; the plain formula just above
// the switch to the Taylor form loses eps / 1e-3.
constexpr double kCloseRootTolerance = 2e-12;

// ----------------------------------------------------------------------------
// Independent helpers (no library code).

TrackParameters<double> DefaultTrack() { return TrackParameters<double>{}; }

double EI(const TrackParameters<double>& t) { return t.E * t.I; }
double RhoA(const TrackParameters<double>& t) { return t.rho * t.A; }
double Beta(const TrackParameters<double>& t) {
  return std::pow(t.s / (4.0 * EI(t)), 0.25);
}
double Vcr(const TrackParameters<double>& t) {
  return std::pow(4.0 * t.s * EI(t) / (RhoA(t) * RhoA(t)), 0.25);
}
double OmegaCr(const TrackParameters<double>& t) {
  return std::sqrt(t.s / RhoA(t));
}
/// Static deflection per unit load, beta / (2 s) (Hetenyi).
double W0(const TrackParameters<double>& t) { return Beta(t) / (2.0 * t.s); }
/// Damping k of foundation damping ratio zeta = k / (2 sqrt(s rhoA)).
double DampingForZeta(const TrackParameters<double>& t, double zeta) {
  return 2.0 * zeta * std::sqrt(t.s * RhoA(t));
}

/// P(i kappa) written out from the beam equation with u = e^{wt + i kappa xi}.
Cx SymbolAt(const TrackParameters<double>& t, double v, Cx w, double kappa) {
  const Cx i(0.0, 1.0);
  const double k2 = kappa * kappa;
  return EI(t) * k2 * k2 - RhoA(t) * v * v * k2 -
         i * v * (t.k + 2.0 * RhoA(t) * w) * kappa + t.s + t.k * w +
         RhoA(t) * w * w;
}

/// P'(lambda) = 4 EI lambda^3 + 2 rhoA v^2 lambda - v (k + 2 rhoA w).
Cx SymbolDerivative(const TrackParameters<double>& t,
                    double v,
                    Cx w,
                    Cx lambda) {
  return 4.0 * EI(t) * lambda * lambda * lambda +
         2.0 * RhoA(t) * v * v * lambda - v * (t.k + 2.0 * RhoA(t) * w);
}

using testing::Integrate;
using testing::VectorIntegrand;

/// B(xi_j, w) = (1/2pi) int e^{i kappa xi} / P(i kappa) d kappa (kappa real),
/// in the scaled variable kappa = beta mu on |mu| <= kCutoff, panels of
/// width 1. Tail: the integrand is s/P = 4/mu^4 (1 + O(mu^-2)); for xi = 0 the
/// tail 2 int_M^inf 4/mu^4 = 8/(3 M^3) is added (remainder < 7 alpha^2/M^5),
/// for xi != 0 integration by parts bounds it by 16/(beta |xi| M^4) (< 1e-12
/// for beta |xi| >= 0.3). Relative to int s/P ~ pi this is far below 1e-10.
std::vector<Cx> FourierGreen(const TrackParameters<double>& t,
                             double v,
                             Cx w,
                             const std::vector<double>& xi) {
  constexpr double kCutoff = 2000.0;
  constexpr double kPanelTolerance = 1e-13;
  const double beta = Beta(t);
  const Cx i(0.0, 1.0);
  const VectorIntegrand f = [&](double mu, std::vector<Cx>* out) {
    const double kappa = beta * mu;
    const Cx inverse = t.s / SymbolAt(t, v, w, kappa);
    for (size_t j = 0; j < xi.size(); ++j) {
      (*out)[j] = inverse * std::exp(i * kappa * xi[j]);
    }
  };
  std::vector<Cx> sum(xi.size(), Cx(0.0));
  for (double a = -kCutoff; a < kCutoff; a += 1.0) {
    Integrate(f, a, a + 1.0, kPanelTolerance, 0, &sum);
  }
  std::vector<Cx> out(xi.size());
  for (size_t j = 0; j < xi.size(); ++j) {
    if (xi[j] == 0.0) sum[j] += 8.0 / (3.0 * kCutoff * kCutoff * kCutoff);
    out[j] = sum[j] * beta / (2.0 * kPi * t.s);
  }
  return out;
}

/// Records the largest error of a test in the XML output (--gtest_output).
void RecordWorst(const char* key, double value) {
  std::ostringstream out;
  out.precision(3);
  out << std::scientific << value;
  ::testing::Test::RecordProperty(key, out.str());
}

double RelativeError(Cx value, Cx reference) {
  return std::abs(value - reference) / std::abs(reference);
}

TrackRoots<double> Roots(const TrackParameters<double>& t, double v, Cx w) {
  return SolveTrackRoots(t, v, Complex<double>(w.real(), w.imag()));
}
Cx B(const TrackRoots<double>& roots, double xi, int n = 0) {
  return ToStd(GreenDerivative(roots, xi, n));
}

// ----------------------------------------------------------------------------
// (1) Static point load: Hetenyi (1946).

TEST(GreenFunction, StaticUndampedMatchesHetenyi) {
  TrackParameters<double> t = DefaultTrack();
  t.k = 0.0;
  const TrackRoots<double> roots = Roots(t, 0.0, 0.0);
  ASSERT_TRUE(roots.valid);
  const double beta = Beta(t);
  const double w0 = W0(t);
  double worst = 0.0;
  for (double bx :
       {-6.0, -3.0, -1.7, -0.7, -1e-3, 0.0, 1e-3, 0.5, 1.2, 3.1, 6.0}) {
    const double xi = bx / beta;
    const double ax = std::abs(bx);
    const double e = std::exp(-ax);
    // w, theta = w', M = -EI w'', Q = -EI w''' per unit load (physics
    // refs 1.1).
    const double deflection = w0 * e * (std::cos(bx) + std::sin(ax));
    const double slope = -(beta * beta / t.s) * e * std::sin(bx);
    const double moment = e * (std::cos(ax) - std::sin(ax)) / (4.0 * beta);
    const double shear = -0.5 * (bx < 0.0 ? -1.0 : 1.0) * e * std::cos(bx);
    SCOPED_TRACE("beta xi = " + std::to_string(bx));
    worst = std::max(worst, RelativeError(B(roots, xi, 0), deflection));
    EXPECT_LE(RelativeError(B(roots, xi, 0), deflection), kTightTolerance);
    EXPECT_LE(std::abs(B(roots, xi, 1) - slope), kTightTolerance * beta * w0);
    EXPECT_LE(std::abs(-EI(t) * B(roots, xi, 2) - moment),
              kTightTolerance / beta);
    EXPECT_LE(std::abs(-EI(t) * B(roots, xi, 3) - shear), kTightTolerance);
  }
  RecordWorst("max_relative_error_deflection", worst);
}

TEST(GreenFunction, TwoUic60RailsDeflectionUnder100kN) {
  TrackParameters<double> t;  // rho 7850, A 0.015372, I 6.11e-5, E 2.1e11
  t.s = 1e8;
  t.k = 0.0;
  EXPECT_NEAR(Beta(t), 1.18146, 5e-6);  // physics refs 1.1 table
  const double deflection_mm = 100e3 * GreenAt(t, 0.0, 0.0, 0.0).real() * 1e3;
  EXPECT_NEAR(deflection_mm, 0.5907, 5e-5);
  // Static value B(0, 0) = 1/(8 EI beta^3) = beta / (2 s), any damping.
  t.k = 1e5;
  EXPECT_LE(RelativeError(GreenAt(t, 0.0, 0.0, 0.0),
                          1.0 / (8.0 * EI(t) * std::pow(Beta(t), 3))),
            kTightTolerance);
}

TEST(GreenFunction, StandingHarmonicLoadClosedForm) {
  // v = 0: B(0, w) = sqrt(2) / (4 EI m^3), m = (r / EI)^(1/4) principal,
  // r = s + k w + rhoA w^2 (root-finding notes 1.2).
  const TrackParameters<double> t = DefaultTrack();
  for (Cx w : {Cx(0.0, 300.0),
               Cx(0.0, 1500.0),
               Cx(-200.0, 100.0),
               Cx(50.0, -4000.0)}) {
    const Cx r = t.s + t.k * w + RhoA(t) * w * w;
    const Cx m = std::pow(r / EI(t), 0.25);
    const Cx expected = std::sqrt(2.0) / (4.0 * EI(t) * m * m * m);
    EXPECT_LE(RelativeError(GreenAt(t, 0.0, w, 0.0), expected), kTightTolerance)
        << w;
  }
}

// ----------------------------------------------------------------------------
// (2) The Fourier representation, integrated numerically.

TEST(GreenFunction, MatchesFourierIntegral) {
  const TrackParameters<double> t = DefaultTrack();  // s = 1e8, k = 1e5
  const double beta = Beta(t);
  const double half_decay = -t.k / (2.0 * RhoA(t));
  std::vector<double> xi;
  for (double bx : {-4.0, -1.5, -0.3, 0.0, 0.3, 1.5, 4.0}) {
    xi.push_back(bx / beta);
  }
  double worst = 0.0;
  for (double v : {0.0, 50.0, 0.9 * Vcr(t)}) {
    for (Cx w : {Cx(0.0),
                 Cx(0.0, 300.0),
                 Cx(0.0, 1000.0),
                 Cx(40.0, 250.0),
                 Cx(0.5 * half_decay, 300.0)}) {
      const TrackRoots<double> roots = Roots(t, v, w);
      ASSERT_TRUE(roots.valid) << "v = " << v << ", w = " << w;
      const std::vector<Cx> reference = FourierGreen(t, v, w, xi);
      for (size_t j = 0; j < xi.size(); ++j) {
        const double err = RelativeError(B(roots, xi[j]), reference[j]);
        worst = std::max(worst, err);
        EXPECT_LE(err, kFourierTolerance)
            << "v = " << v << ", w = " << w << ", beta xi = " << beta * xi[j];
      }
    }
  }
  RecordWorst("max_relative_error", worst);
}

TEST(GreenFunction, MatchesFourierIntegralAtLargeFrequency) {
  // |w| far above omega_cr (910 1/s): roots |mu| ~ 10, coefficients spread.
  const TrackParameters<double> t = DefaultTrack();
  const double beta = Beta(t);
  const std::vector<double> xi{-0.3 / beta, 0.0, 0.3 / beta, 1.0 / beta};
  for (Cx w : {Cx(0.0, 2e4), Cx(1e3, 1e4)}) {
    const TrackRoots<double> roots = Roots(t, 50.0, w);
    ASSERT_TRUE(roots.valid);
    const std::vector<Cx> reference = FourierGreen(t, 50.0, w, xi);
    for (size_t j = 0; j < xi.size(); ++j) {
      EXPECT_LE(RelativeError(B(roots, xi[j]), reference[j]), kFourierTolerance)
          << "w = " << w << ", xi = " << xi[j];
    }
  }
}

// ----------------------------------------------------------------------------
// (3) Jump conditions, the homogeneous ODE, decay, residue identities.

TEST(GreenFunction, JumpConditionsAtTheLoad) {
  const TrackParameters<double> t = DefaultTrack();
  const double beta = Beta(t);
  const double w0 = W0(t);
  for (double v : {0.0, 50.0, 0.9 * Vcr(t)}) {
    for (Cx w : {Cx(0.0), Cx(40.0, 250.0), Cx(-150.0, 2000.0)}) {
      const TrackRoots<double> roots = Roots(t, v, w);
      ASSERT_TRUE(roots.valid);
      for (int n = 0; n <= 3; ++n) {
        const Cx ahead = B(roots, 0.0, n);  // xi -> 0+
        const Cx behind = B(roots, -1e-300, n);
        // Directly from the behind pair, P' from the polynomial.
        Cx behind_sum(0.0);
        for (const Complex<double>& l : roots.behind) {
          behind_sum -=
              std::pow(ToStd(l), n) / SymbolDerivative(t, v, w, ToStd(l));
        }
        const double scale = w0 * std::pow(beta, n);
        SCOPED_TRACE("v = " + std::to_string(v) + ", n = " + std::to_string(n));
        EXPECT_LE(std::abs(behind - behind_sum), kTightTolerance * scale);
        if (n < 3) {
          EXPECT_LE(std::abs(ahead - behind), kTightTolerance * scale);
        } else {
          // EI (u'''(0+) - u'''(0-)) = +1: unit downward load.
          EXPECT_LE(std::abs(EI(t) * (ahead - behind) - 1.0), kTightTolerance);
        }
      }
    }
  }
}

TEST(GreenFunction, SatisfiesHomogeneousOdeAwayFromTheLoad) {
  // EI B'''' + rhoA v^2 B'' - v (k + 2 rhoA w) B' + (s + k w + rhoA w^2) B = 0
  // with B', B'', B'''' from O(h^4) central differences of B itself.
  const TrackParameters<double> t = DefaultTrack();
  const double beta = Beta(t);
  const double h = 0.04 / beta;
  struct Case {
    double v;
    Cx w;
  };
  for (const Case& c : {Case{50.0, Cx(40.0, 250.0)},
                        Case{0.9 * Vcr(t), Cx(0.0)},
                        Case{0.0, Cx(-100.0, 700.0)}}) {
    const TrackRoots<double> roots = Roots(t, c.v, c.w);
    ASSERT_TRUE(roots.valid);
    for (double bx : {-2.0, -0.7, 0.6, 1.8}) {
      const double xi = bx / beta;
      std::array<Cx, 7> f;
      for (int j = -3; j <= 3; ++j) f[j + 3] = B(roots, xi + j * h);
      const Cx d1 = (f[1] - 8.0 * f[2] + 8.0 * f[4] - f[5]) / (12.0 * h);
      const Cx d2 = (-f[1] + 16.0 * f[2] - 30.0 * f[3] + 16.0 * f[4] - f[5]) /
                    (12.0 * h * h);
      const Cx d4 = (-f[0] + 12.0 * f[1] - 39.0 * f[2] + 56.0 * f[3] -
                     39.0 * f[4] + 12.0 * f[5] - f[6]) /
                    (6.0 * std::pow(h, 4));
      const Cx t4 = EI(t) * d4;
      const Cx t2 = RhoA(t) * c.v * c.v * d2;
      const Cx t1 = -c.v * (t.k + 2.0 * RhoA(t) * c.w) * d1;
      const Cx t0 = (t.s + t.k * c.w + RhoA(t) * c.w * c.w) * f[3];
      const double size =
          std::abs(t4) + std::abs(t2) + std::abs(t1) + std::abs(t0);
      EXPECT_LE(std::abs(t4 + t2 + t1 + t0), kOdeTolerance * size)
          << "v = " << c.v << ", w = " << c.w << ", beta xi = " << bx;
    }
  }
}

TEST(GreenFunction, DecaysAwayFromTheLoad) {
  const TrackParameters<double> t = DefaultTrack();
  const double beta = Beta(t);
  for (double v : {0.0, 50.0}) {
    for (Cx w : {Cx(0.0), Cx(40.0, 250.0)}) {
      const TrackRoots<double> roots = Roots(t, v, w);
      const double b0 = std::abs(B(roots, 0.0));
      EXPECT_LT(std::abs(B(roots, 20.0 / beta)), 1e-6 * b0);
      EXPECT_LT(std::abs(B(roots, -20.0 / beta)), 1e-6 * b0);
    }
  }
}

TEST(GreenFunction, ResidueIdentities) {
  // sum over all four roots of lambda^m / P'(lambda): 0 for m = 0, 1, 2 and
  // 1/EI for m = 3 (P' from the polynomial, not from the root product).
  const TrackParameters<double> t = DefaultTrack();
  TrackParameters<double> undamped = t;
  undamped.k = 0.0;
  struct Case {
    TrackParameters<double> track;
    double v;
    Cx w;
  };
  const std::vector<Case> cases = {{undamped, 0.0, Cx(0.0)},
                                   {t, 0.0, Cx(0.0)},
                                   {t, 50.0, Cx(40.0, 250.0)},
                                   {t, 0.9 * Vcr(t), Cx(0.0, 1e3)},
                                   {t, 100.0, Cx(0.0, 1e6)},
                                   {t, 300.0, Cx(5e3, -3e4)}};
  for (const Case& c : cases) {
    const TrackRoots<double> roots = Roots(c.track, c.v, c.w);
    ASSERT_TRUE(roots.valid) << c.w;
    std::array<Cx, 4> all{ToStd(roots.ahead[0]),
                          ToStd(roots.ahead[1]),
                          ToStd(roots.behind[0]),
                          ToStd(roots.behind[1])};
    for (int m = 0; m <= 3; ++m) {
      Cx sum(0.0);
      double size = 0.0;
      for (const Cx& l : all) {
        const Cx term = std::pow(l, m) / SymbolDerivative(c.track, c.v, c.w, l);
        sum += term;
        size += std::abs(term);
      }
      const Cx expected = m == 3 ? Cx(1.0 / EI(c.track)) : Cx(0.0);
      EXPECT_LE(std::abs(sum - expected), kTightTolerance * size)
          << "m = " << m << ", w = " << c.w;
    }
  }
}

// ----------------------------------------------------------------------------
// (4) Moving load: Kenney (1954) / Fryba (1972) and the derived tables.

TEST(GreenFunction, KenneyUndampedMovingLoad) {
  TrackParameters<double> t = DefaultTrack();
  t.k = 0.0;
  const double beta = Beta(t);
  const std::array<std::pair<double, double>, 4> table = {
      {{0.3, 1.0483}, {0.5, 1.1547}, {0.7, 1.4003}, {0.9, 2.2942}}};
  double worst_table = 0.0, worst_closed = 0.0;
  for (const auto& [alpha, amplification] : table) {
    const TrackRoots<double> roots = Roots(t, alpha * Vcr(t), 0.0);
    ASSERT_TRUE(roots.valid);
    const double ratio = B(roots, 0.0).real() / W0(t);
    EXPECT_NEAR(ratio, amplification, kTableTolerance) << alpha;
    const double a = std::sqrt(1.0 - alpha * alpha);
    const double b = std::sqrt(1.0 + alpha * alpha);
    EXPECT_NEAR(ratio, 1.0 / a, kClosedFormTolerance) << alpha;
    worst_table = std::max(worst_table, std::abs(ratio - amplification));
    // Whole line: w/w0 = e^{-a beta |xi|} [cos(b beta xi) + (a/b) sin(b beta
    // |xi|)] / a.
    for (double bx : {-5.0, -2.0, -0.4, 0.4, 1.1, 2.5, 5.0}) {
      const double ax = std::abs(bx);
      const double expected = std::exp(-a * ax) *
                              (std::cos(b * bx) + (a / b) * std::sin(b * ax)) /
                              a;
      worst_closed = std::max(worst_closed,
                              std::abs(B(roots, bx / beta) / W0(t) - expected));
      EXPECT_NEAR(
          B(roots, bx / beta).real() / W0(t), expected, kClosedFormTolerance)
          << "alpha = " << alpha << ", beta xi = " << bx;
      EXPECT_NEAR(
          B(roots, bx / beta).imag() / W0(t), 0.0, kClosedFormTolerance);
    }
  }
  RecordWorst("max_table_deviation", worst_table);
  RecordWorst("max_closed_form_error", worst_closed);
}

TEST(GreenFunction, DampedMovingLoadTable) {
  // w(0)/w0 of physics-references.md 1.2, zeta = k / (2 sqrt(s rhoA)).
  struct Entry {
    double alpha, zeta, amplification;
  };
  const std::vector<Entry> table = {{0.9, 0.1, 1.9667},
                                    {0.9, 0.2, 1.5119},
                                    {0.5, 0.01, 1.1546},
                                    {0.5, 0.3, 1.1062},
                                    {0.5, 1.0, 0.8230},
                                    {0.7, 0.05, 1.3937},
                                    {0.7, 0.5, 1.0168},
                                    {0.9, 0.01, 2.2898},
                                    {0.9, 1.0, 0.5128},
                                    {0.95, 0.05, 2.7493},
                                    {0.95, 0.3, 1.1093},
                                    {0.95, 0.01, 3.1786}};
  double worst = 0.0;
  for (const Entry& e : table) {
    TrackParameters<double> t = DefaultTrack();
    t.k = DampingForZeta(t, e.zeta);
    const double ratio = GreenAt(t, e.alpha * Vcr(t), 0.0, 0.0).real() / W0(t);
    EXPECT_NEAR(ratio, e.amplification, kTableTolerance)
        << "alpha = " << e.alpha << ", zeta = " << e.zeta;
    worst = std::max(worst, std::abs(ratio - e.amplification));
  }
  RecordWorst("max_table_deviation", worst);
}

TEST(GreenFunction, ReceptanceTable) {
  // g(Omega') = G / (beta / 2s) of physics-references.md 1.5 (zeta = 0.1).
  // The table uses e^{i Omega t}; railid uses e^{wt}, so w = i Omega with
  // Omega = Omega' omega_cr. Its denominator EI kappa^4 - rhoA (Omega - v
  // kappa)^2
  // + i k (Omega - v kappa) + s is exactly P(i kappa) at w = i Omega, so
  // g = B(0, i Omega) / (beta / 2s) with no conjugation; Im g < 0 is the
  // passive (lagging) sign of a receptance under e^{i Omega t}.
  struct Entry {
    double alpha, omega, re, im;
  };
  const std::vector<Entry> table = {{0.0, 0.0, 1.000000, 0.000000},
                                    {0.0, 0.5, 1.226548, -0.122339},
                                    {0.0, 0.9, 2.302583, -1.471934},
                                    {0.0, 1.5, -0.473660, -0.679527},
                                    {0.3, 0.0, 1.046915, 0.000000},
                                    {0.3, 0.5, 1.348239, -0.185074},
                                    {0.3, 0.9, 0.856095, -1.928785},
                                    {0.3, 1.5, -0.370676, -0.703030},
                                    {0.8, 0.0, 1.595648, 0.000000},
                                    {0.8, 0.5, 0.593681, -0.952238},
                                    {0.8, 0.9, 0.297920, -0.726649},
                                    {0.8, 1.5, -0.008119, -0.578203}};
  TrackParameters<double> t = DefaultTrack();
  t.k = DampingForZeta(t, 0.1);
  double worst = 0.0;
  for (const Entry& e : table) {
    const Cx w(0.0, e.omega * OmegaCr(t));
    const Cx g = GreenAt(t, e.alpha * Vcr(t), w, 0.0) / W0(t);
    EXPECT_NEAR(g.real(), e.re, kReceptanceTolerance)
        << "alpha " << e.alpha << " Omega' " << e.omega;
    EXPECT_NEAR(g.imag(), e.im, kReceptanceTolerance)
        << "alpha " << e.alpha << " Omega' " << e.omega;
    worst = std::max(worst, std::abs(g - Cx(e.re, e.im)));
  }
  RecordWorst("max_table_deviation", worst);
}

// ----------------------------------------------------------------------------
// (5) ceres::Jet derivatives against central differences.

constexpr int kLanes = 8;
using Jet = ceres::Jet<double, kLanes>;
enum Lane { kS, kK, kV, kReW, kImW, kXi, kE, kRho };

struct Point {
  std::array<double, kLanes> x;  // s, k, v, Re w, Im w, xi, E, rho
};

Cx GreenOfPoint(const Point& p) {
  TrackParameters<double> t = DefaultTrack();
  t.s = p.x[kS];
  t.k = p.x[kK];
  t.E = p.x[kE];
  t.rho = p.x[kRho];
  return GreenAt(t, p.x[kV], Cx(p.x[kReW], p.x[kImW]), p.x[kXi]);
}

TEST(GreenFunction, JetDerivativesMatchCentralDifferences) {
  const TrackParameters<double> base = DefaultTrack();
  const double beta = Beta(base);
  const double vcr = Vcr(base);
  const double wcr = OmegaCr(base);
  // Reference scales per lane (step = 1e-5 scale; error scale |B| / scale).
  const std::array<double, kLanes> scale{
      base.s, 1e5, vcr, wcr, wcr, 1.0 / beta, base.E, base.rho};
  struct Case {
    const char* name;
    double k, v;
    Cx w;
    double beta_xi;
  };
  const std::vector<Case> cases = {
      {"static undamped", 0.0, 0.0, Cx(0.0), 0.4},
      {"moving undamped", 0.0, 0.5 * vcr, Cx(0.0), -0.8},
      {"tiny damping", 1e-3, 100.0, Cx(0.0, 300.0), 0.7},
      {"tiny damping behind", 1e-3, 100.0, Cx(0.0, 300.0), -1.1},
      {"typical", 1e5, 50.0, Cx(40.0, 250.0), 0.6},
      {"typical behind", 1e5, 50.0, Cx(40.0, 250.0), -0.9},
      {"typical at load", 1e5, 50.0, Cx(-100.0, 1500.0), 0.0},
      {"standing harmonic", 1e5, 0.0, Cx(-50.0, 700.0), 1.3},
      {"fast, large |w|", 2e5, 0.9 * vcr, Cx(200.0, 5000.0), -0.5},
  };
  double worst = 0.0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Point p;
    p.x = {base.s,
           c.k,
           c.v,
           c.w.real(),
           c.w.imag(),
           c.beta_xi / beta,
           base.E,
           base.rho};
    TrackParameters<Jet> t;
    t.rho = Jet(p.x[kRho], kRho);
    t.A = Jet(base.A);
    t.I = Jet(base.I);
    t.E = Jet(p.x[kE], kE);
    t.s = Jet(p.x[kS], kS);
    t.k = Jet(p.x[kK], kK);
    const Jet v(p.x[kV], kV);
    const Complex<Jet> w(Jet(p.x[kReW], kReW), Jet(p.x[kImW], kImW));
    const TrackRoots<Jet> roots = SolveTrackRoots(t, v, w);
    ASSERT_TRUE(roots.valid);
    const Complex<Jet> g = Green(roots, Jet(p.x[kXi], kXi));
    const Cx value = GreenOfPoint(p);
    EXPECT_LE(RelativeError(ToStd(g), value), kTightTolerance);
    for (int lane = 0; lane < kLanes; ++lane) {
      if (lane == kXi && c.beta_xi == 0.0) continue;  // B''' jumps at xi = 0
      const double h = 1e-5 * scale[lane];
      Point plus = p, minus = p;
      plus.x[lane] += h;
      minus.x[lane] -= h;
      const Cx fd = (GreenOfPoint(plus) - GreenOfPoint(minus)) / (2.0 * h);
      const Cx jet(g.re.v[lane], g.im.v[lane]);
      const double tolerance =
          kDerivativeTolerance *
          std::max(std::abs(fd), std::abs(value) / scale[lane]);
      EXPECT_LE(std::abs(jet - fd), tolerance)
          << "lane " << lane << ": jet " << jet << ", fd " << fd;
      worst = std::max(worst,
                       std::abs(jet - fd) / (tolerance / kDerivativeTolerance));
    }
  }
  RecordWorst("max_scaled_jet_minus_fd", worst);
}

// ----------------------------------------------------------------------------
// Close roots of one set: divided differences.

/// g[a, b] for g(l) = l^n e^{l xi} / (EI (l - c)(l - d)) by the contour
/// integral (1/2 pi i) oint g(z) / ((z - a)(z - b)) dz on a circle around a, b
/// (trapezoidal rule, long double): exact also for a = b.
CxL ContourPairSum(
    CxL a, CxL b, CxL c, CxL d, long double ei, long double xi, int n) {
  const CxL m = 0.5L * (a + b);
  const long double radius = 0.4L * std::min(std::abs(m - c), std::abs(m - d));
  constexpr int kNodes = 512;
  CxL sum = 0.0L;
  for (int j = 0; j < kNodes; ++j) {
    const long double theta =
        2.0L * 3.14159265358979323846264338327950L * j / kNodes;
    const CxL z = m + std::polar(radius, theta);
    const CxL g = std::pow(z, n) * std::exp(z * xi) / (ei * (z - c) * (z - d));
    sum += g * (z - m) / ((z - a) * (z - b));
  }
  return sum / static_cast<long double>(kNodes);
}

TEST(GreenFunction, CloseRootsUseDividedDifferences) {
  const TrackParameters<double> t = DefaultTrack();
  const double beta = Beta(t);
  const Cx m = beta * Cx(-1.0, 0.8);
  const Cx c = beta * Cx(0.9, 1.1);
  const Cx d = beta * Cx(1.2, -0.7);
  const Cx direction = std::polar(1.0, 0.7);
  double worst = 0.0;
  for (double ratio : {2e-3, 1.001e-3, 0.999e-3, 5e-4, 1e-5, 1e-8, 0.0}) {
    const Cx h = ratio * std::abs(m) * direction;
    TrackRoots<double> roots;
    roots.ahead = {Complex<double>((m + 0.5 * h).real(), (m + 0.5 * h).imag()),
                   Complex<double>((m - 0.5 * h).real(), (m - 0.5 * h).imag())};
    roots.behind = {Complex<double>(c.real(), c.imag()),
                    Complex<double>(d.real(), d.imag())};
    roots.EI = EI(t);
    roots.valid = true;
    const CxL a(roots.ahead[0].re, roots.ahead[0].im);
    const CxL b(roots.ahead[1].re, roots.ahead[1].im);
    for (int n = 0; n <= 4; ++n) {
      for (double bx : {0.0, 0.5, 3.0}) {
        const CxL ref =
            ContourPairSum(a, b, CxL(c), CxL(d), EI(t), bx / beta, n);
        const Cx reference(static_cast<double>(ref.real()),
                           static_cast<double>(ref.imag()));
        const Cx value = B(roots, bx / beta, n);
        worst = std::max(worst, RelativeError(value, reference));
        EXPECT_LE(RelativeError(value, reference), kCloseRootTolerance)
            << "|h|/|m| = " << ratio << ", n = " << n << ", beta xi = " << bx;
        if (ratio >= 5e-4 && ratio > 0.0) {
          // Plain residue formula in double at moderately close roots.
          const Cx la = ToStd(roots.ahead[0]);
          const Cx lb = ToStd(roots.ahead[1]);
          const double xi = bx / beta;
          const Cx plain = std::pow(la, n) * std::exp(la * xi) /
                               (EI(t) * (la - lb) * (la - c) * (la - d)) +
                           std::pow(lb, n) * std::exp(lb * xi) /
                               (EI(t) * (lb - la) * (lb - c) * (lb - d));
          EXPECT_LE(RelativeError(value, plain), 1e-11) << "ratio " << ratio;
        }
      }
    }
  }
  RecordWorst("max_relative_error_vs_contour", worst);
}

// Double root of P in lambda (P = dP/dlambda = 0) near (w, lambda) by Newton in
// long double.
void FindBranchPoint(const TrackParameters<double>& t,
                     double speed,
                     CxL* w,
                     CxL* lambda) {
  const long double ei = EI(t), rhoa = RhoA(t), k = t.k, s = t.s, v = speed;
  for (int iter = 0; iter < 60; ++iter) {
    const CxL l = *lambda, z = *w;
    const CxL P = ei * l * l * l * l + rhoa * v * v * l * l -
                  v * (k + 2.0L * rhoa * z) * l + s + k * z + rhoa * z * z;
    const CxL Pl = 4.0L * ei * l * l * l + 2.0L * rhoa * v * v * l -
                   v * (k + 2.0L * rhoa * z);
    const CxL Pw = -2.0L * v * rhoa * l + k + 2.0L * rhoa * z;
    const CxL Pll = 12.0L * ei * l * l + 2.0L * rhoa * v * v;
    const CxL Plw = -2.0L * v * rhoa;
    // [Pl Pw; Pll Plw] [dl; dw] = -[P; Pl]
    const CxL det = Pl * Plw - Pw * Pll;
    const CxL dl = (-P * Plw + Pw * Pl) / det;
    const CxL dw = (-Pl * Pl + Pll * P) / det;
    *lambda += dl;
    *w += dw;
  }
}

TEST(GreenFunction, RemovableCollisionMatchesFourierIntegral) {
  // Root-finding notes 1.3 (EI = 6.42e6, rhoA = 60.3, s = 1e8, k = 5e4,
  // v = 100): two behind roots collide at w_b = -360.812 + 1250.442 i, right of
  // the abscissa -414.594: B stays analytic there (removable collision).
  const TrackParameters<double> t = testing::NotesTrack();
  const double v = 100.0;
  CxL w(-360.812L, 1250.442L);
  const TrackRoots<double> guess = Roots(t, v, Cx(-360.812, 1250.442));
  CxL lambda = 0.5L * CxL(ToStd(guess.behind[0]) + ToStd(guess.behind[1]));
  FindBranchPoint(t, v, &w, &lambda);
  const Cx wb(static_cast<double>(w.real()), static_cast<double>(w.imag()));
  EXPECT_NEAR(wb.real(), -360.812, 1e-3);
  EXPECT_NEAR(wb.imag(), 1250.442, 1e-3);
  EXPECT_GT(wb.real(), SignSelectionAbscissa(t));
  const TrackRoots<double> roots = Roots(t, v, wb);
  ASSERT_TRUE(roots.valid);
  const Cx gap = ToStd(roots.behind[0]) - ToStd(roots.behind[1]);
  EXPECT_LT(std::abs(gap),
            1e-3 * std::abs(ToStd(roots.behind[0])));  // Taylor path
  const double beta = Beta(t);
  const std::vector<double> xi{
      -3.0 / beta, -1.0 / beta, -0.3 / beta, 0.5 / beta};
  const std::vector<Cx> reference = FourierGreen(t, v, wb, xi);
  double worst = 0.0;
  for (size_t j = 0; j < xi.size(); ++j) {
    worst = std::max(worst, RelativeError(B(roots, xi[j]), reference[j]));
    EXPECT_LE(RelativeError(B(roots, xi[j]), reference[j]), kFourierTolerance)
        << xi[j];
  }
  RecordWorst("max_relative_error", worst);
}

// ----------------------------------------------------------------------------
// (6) Validity region of sign selection.

TEST(GreenFunction, SignSelectionAbscissaIsTheRightmostSpectrumPoint) {
  // Re w0 over the real-kappa roots of rhoA w0^2 + k w0 + EI kappa^4 + s = 0,
  // maximised over a kappa grid, equals the closed form (under- and
  // over-damped).
  for (double k : {1e5, 3e5, 5e5, 2e6}) {
    TrackParameters<double> t = DefaultTrack();
    t.k = k;
    double rightmost = -std::numeric_limits<double>::infinity();
    for (int j = 0; j <= 4000; ++j) {
      const double kappa = 1e-3 * j * Beta(t);
      const Cx disc =
          Cx(k * k - 4.0 * RhoA(t) * (EI(t) * std::pow(kappa, 4) + t.s));
      for (double sign : {-1.0, 1.0}) {
        rightmost =
            std::max(rightmost,
                     ((-k + sign * std::sqrt(disc)) / (2.0 * RhoA(t))).real());
      }
    }
    EXPECT_NEAR(SignSelectionAbscissa(t), rightmost, 1e-9 * std::abs(rightmost))
        << "k = " << k;
  }
}

TEST(GreenFunction, RealWavenumberRootOnTheAbscissa) {
  // Under-damped: w = -k/(2 rhoA) + i (v kappa + sqrt((EI kappa^4 + s)/rhoA -
  // (k/2rhoA)^2)) puts lambda = i kappa on the imaginary axis.
  const TrackParameters<double> t = DefaultTrack();
  const double a = SignSelectionAbscissa(t);
  EXPECT_DOUBLE_EQ(a, -t.k / (2.0 * RhoA(t)));
  const double beta = Beta(t);
  const double v = 50.0;
  for (double kappa : {0.0, 0.4 * beta, 1.5 * beta}) {
    const double damped =
        std::sqrt((EI(t) * std::pow(kappa, 4) + t.s) / RhoA(t) - a * a);
    const Cx w(a, v * kappa + damped);
    const std::array<Complex<double>, 5> c =
        TrackQuarticCoefficients(t, v, Complex<double>(w.real(), w.imag()));
    Cx p(0.0);
    const Cx l(0.0, kappa);
    for (int n = 4; n >= 0; --n) p = p * l + ToStd(c[n]);
    // Size of the individual terms of P(i kappa).
    const double size = EI(t) * std::pow(kappa, 4) +
                        RhoA(t) * v * v * kappa * kappa +
                        v * (t.k + 2.0 * RhoA(t) * std::abs(w)) * kappa + t.s +
                        t.k * std::abs(w) + RhoA(t) * std::norm(w);
    EXPECT_LE(std::abs(p), kTightTolerance * size) << "kappa = " << kappa;
    EXPECT_LE(std::abs(SymbolAt(t, v, w, kappa)), kTightTolerance * size);
    // The solver sees a root on the axis: no sign split.
    EXPECT_FALSE(Roots(t, v, w).valid) << "kappa = " << kappa;
    EXPECT_THROW(GreenAt(t, v, w, 0.0), InternalError);
  }
}

TEST(GreenFunction, JustRightOfTheAbscissaMatchesFourierIntegral) {
  const TrackParameters<double> t = DefaultTrack();
  const double a = SignSelectionAbscissa(t);
  const double beta = Beta(t);
  const double v = 50.0;
  const double kappa = 0.4 * beta;
  const double damped =
      std::sqrt((EI(t) * std::pow(kappa, 4) + t.s) / RhoA(t) - a * a);
  const Cx w(0.98 * a, v * kappa + damped);  // 2 % right of the line
  const TrackRoots<double> roots = Roots(t, v, w);
  ASSERT_TRUE(roots.valid);
  const std::vector<double> xi{-1.5 / beta, 0.0, 0.3 / beta, 1.5 / beta};
  const std::vector<Cx> reference = FourierGreen(t, v, w, xi);
  for (size_t j = 0; j < xi.size(); ++j) {
    EXPECT_LE(RelativeError(B(roots, xi[j]), reference[j]), kFourierTolerance)
        << xi[j];
  }
}

TEST(GreenFunction, SignSelectionJumpsAcrossTheSpectrumLine) {
  // Left of the abscissa sign selection is a different function, not the
  // continuation: crossing the line where a real-kappa root sits, B jumps by
  // the residue of that root; where the line carries no spectrum (real w at
  // v = 0, |Im w| below sqrt(s/rhoA - (k/2rhoA)^2)) it is continuous.
  const TrackParameters<double> t = DefaultTrack();
  const double a = SignSelectionAbscissa(t);
  const double eps = 1e-7 * std::abs(a);
  const double beta = Beta(t);
  const double v = 50.0;
  const double kappa = 0.4 * beta;
  const double on_line =
      v * kappa +
      std::sqrt((EI(t) * std::pow(kappa, 4) + t.s) / RhoA(t) - a * a);
  const Cx right = GreenAt(t, v, Cx(a + eps, on_line), 0.0);
  const Cx left = GreenAt(t, v, Cx(a - eps, on_line), 0.0);
  EXPECT_GT(std::abs(right - left), 0.1 * std::abs(right));
  const Cx right0 = GreenAt(t, 0.0, Cx(a + eps, 0.0), 0.0);
  const Cx left0 = GreenAt(t, 0.0, Cx(a - eps, 0.0), 0.0);
  EXPECT_LT(std::abs(right0 - left0), 1e-5 * std::abs(right0));
}

TEST(GreenFunction, OverdampedAbscissaHasZeroWavenumberRoot) {
  TrackParameters<double> t = DefaultTrack();
  t.k = 5e5;  // k^2 > 4 rhoA s
  const double a = SignSelectionAbscissa(t);
  // lambda = 0 (kappa = 0) is a root of P at w = a: P(0) = s + k a + rhoA a^2.
  EXPECT_LE(std::abs(t.s + t.k * a + RhoA(t) * a * a), kTightTolerance * t.s);
  EXPECT_FALSE(Roots(t, 80.0, a).valid);
  EXPECT_TRUE(Roots(t, 80.0, a + 1e-2 * std::abs(a)).valid);
  EXPECT_TRUE(Roots(t, 80.0, Cx(a + 1e-2 * std::abs(a), 100.0)).valid);
  // v = 0: all four roots meet at 0 (B(0, w) = sqrt(2)/(4 EI m^3), m^4 = r/EI,
  // r ~ (k + 2 rhoA a)(w - a)), so B grows like (w - a)^(-3/4): a genuine
  // branch point, not a removable one.
  const double ratio = std::abs(GreenAt(t, 0.0, a + 1e-4 * std::abs(a), 0.0) /
                                GreenAt(t, 0.0, a + 1e-3 * std::abs(a), 0.0));
  EXPECT_NEAR(ratio, std::pow(10.0, 0.75), 1e-3 * ratio);
}

// ----------------------------------------------------------------------------
// Receptance matrix.

TEST(GreenFunction, ReceptanceMatrixUsesObservationMinusLoad) {
  const Parameters<double> p;
  const DerivedQuantities<double> d = Derive(p);
  const TrackParameters<double> t = DefaultTrack();
  for (double v : {0.0, 60.0}) {
    const Cx w(-30.0, 400.0);
    const TrackRoots<double> roots = Roots(t, v, w);
    const auto G = ReceptanceMatrix(roots, d.L);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        EXPECT_EQ(ToStd(G[i][j]), GreenAt(t, v, w, d.L[i] - d.L[j]));
        if (v == 0.0) {
          EXPECT_LE(std::abs(ToStd(G[i][j]) - ToStd(G[j][i])),
                    kTightTolerance * std::abs(ToStd(G[i][i])));
        }
      }
    }
    // Moving: the wheel ahead (i = 0) feels the trailing load (j = 1) through
    // the ahead roots (xi > 0), which differs from the reverse when v > 0.
    if (v > 0.0) {
      EXPECT_GT(std::abs(ToStd(G[0][1]) - ToStd(G[1][0])),
                1e-3 * std::abs(ToStd(G[0][1])));
    }
  }
}

}  // namespace green_function_test
}  // namespace railid
