// SPDX-License-Identifier: MIT
// The layered-track Green's function (issue 17) against references it shares
// no code with: an adaptive Gauss-Kronrod wavenumber integral of the
// impedance-chain form (rail on pad in series with the sleeper mass on the
// ballast, written as continued fractions, not as the polynomial P), Hetenyi's
// static closed form with the series stiffness, the v = 0 closed-form
// receptance of the wavenumber-domain equations (Thompson, Railway Noise and
// Vibration, ch. 3 form), the Winkler Green's function for m_sleeper -> 0, and
// central differences for ceres::Jet. Reference figures:
// docs/references/layered-track-and-output-only.md sec. 1.
#include "railid/track/layered_green_function.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "ceres/jet.h"
#include "railid/track/green_function.h"
#include "testing/gauss_kronrod.h"

namespace railid {
namespace layered_green_function_test {

using Cx = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

/// Zhai, Wang and Lin (2004), per rail seat x 2 rails / 0.6 m, computed here
/// from the per-seat values (not from the library's defaults).
TrackParameters<double> ZhaiThreeLayer() {
  constexpr double kSeat = 2.0 / 0.6;  // rails per metre of sleeper spacing
  TrackParameters<double> t;
  t.E = 2.059e11;
  t.I = 2.0 * 3.217e-5;
  t.rho = 7850.0;
  t.A = 2.0 * 60.64 / t.rho;
  t.foundation = FoundationModel::kThreeLayer;
  t.layers.s_pad = 6.5e7 * kSeat;
  t.layers.k_pad = 7.5e4 * kSeat;
  t.layers.m_sleeper = 125.5 * kSeat;
  t.layers.s_ballast = 137.75e6 * kSeat;
  t.layers.k_ballast = 5.88e4 * kSeat;
  t.layers.m_ballast = 531.4 * kSeat;
  t.layers.s_subgrade = 77.5e6 * kSeat;
  t.layers.k_subgrade = 3.115e4 * kSeat;
  return t;
}

/// Low-frequency series of two Kelvin elements: s = s1 s2 / (s1 + s2),
/// k = dK/dp at p = 0 = (k1 s2^2 + k2 s1^2) / (s1 + s2)^2.
void Series(double s1, double k1, double s2, double k2, double* s, double* k) {
  *s = s1 * s2 / (s1 + s2);
  *k = (k1 * s2 * s2 + k2 * s1 * s1) / ((s1 + s2) * (s1 + s2));
}

/// The two-layer version: ballast and subgrade in series, massless.
TrackParameters<double> ZhaiTwoLayer() {
  TrackParameters<double> t = ZhaiThreeLayer();
  t.foundation = FoundationModel::kTwoLayer;
  Series(t.layers.s_ballast,
         t.layers.k_ballast,
         t.layers.s_subgrade,
         t.layers.k_subgrade,
         &t.layers.s_ballast,
         &t.layers.k_ballast);
  return t;
}

double EI(const TrackParameters<double>& t) { return t.E * t.I; }

/// Rail and sleeper receptances in the wavenumber domain at p = w - i v kappa,
/// from the impedance chain: foundation impedance seen by the rail
/// Z = 1 / (1/K_p + 1/(m_s p^2 + Z_below)), Z_below = K_b (two layers) or
/// 1 / (1/K_b + 1/(m_b p^2 + K_f)) (three layers).
void ChainReceptance(const TrackParameters<double>& t,
                     double v,
                     Cx w,
                     double kappa,
                     Cx* rail,
                     Cx* sleeper) {
  const FoundationLayers<double>& f = t.layers;
  const Cx p = w - Cx(0.0, v * kappa);
  const Cx Kp = f.s_pad + f.k_pad * p;
  const Cx Kb = f.s_ballast + f.k_ballast * p;
  Cx below = Kb;
  if (t.foundation == FoundationModel::kThreeLayer) {
    const Cx Kf = f.s_subgrade + f.k_subgrade * p;
    below = 1.0 / (1.0 / Kb + 1.0 / (f.m_ballast * p * p + Kf));
  }
  const Cx sleeper_stiffness = f.m_sleeper * p * p + below;
  const Cx Z = 1.0 / (1.0 / Kp + 1.0 / sleeper_stiffness);
  const double k2 = kappa * kappa;
  *rail = 1.0 / (EI(t) * k2 * k2 + t.rho * t.A * p * p + Z);
  // Force through the pad divides between pad and sleeper: w_s = w_r K_p /
  // (K_p + m_s p^2 + Z_below).
  *sleeper = *rail * Kp / (Kp + sleeper_stiffness);
}

/// Hetenyi: (1/2pi) int e^{i kappa xi} / (EI kappa^4 + s) d kappa.
double Hetenyi(double EI, double s, double xi) {
  const double beta = std::pow(s / (4.0 * EI), 0.25);
  const double x = beta * std::abs(xi);
  return beta / (2.0 * s) * std::exp(-x) * (std::cos(x) + std::sin(x));
}

/// B and B_s at xi_j by the wavenumber integral of the chain receptance,
/// minus the Hetenyi integrand 1/(EI kappa^4 + s_ref) (added back in closed
/// form), so the remainder decays like kappa^-6 and |kappa| <= 400 suffices.
void FourierLayered(const TrackParameters<double>& t,
                    double v,
                    Cx w,
                    const std::vector<double>& xi,
                    std::vector<Cx>* rail,
                    std::vector<Cx>* sleeper) {
  const double s_ref = 1e8;
  const size_t n = xi.size();
  const testing::VectorIntegrand f = [&](double kappa, std::vector<Cx>* out) {
    Cx r, s;
    ChainReceptance(t, v, w, kappa, &r, &s);
    const double k2 = kappa * kappa;
    const Cx smooth = s_ref * (r - 1.0 / (EI(t) * k2 * k2 + s_ref));
    for (size_t j = 0; j < n; ++j) {
      const Cx e = std::exp(Cx(0.0, kappa * xi[j]));
      (*out)[j] = smooth * e;
      (*out)[n + j] = s_ref * s * e;
    }
  };
  std::vector<Cx> sum(2 * n, Cx(0.0));
  constexpr double kCutoff = 400.0;
  for (double a = -kCutoff; a < kCutoff; a += 0.5) {
    testing::Integrate(f, a, a + 0.5, 1e-14, 0, &sum);
  }
  rail->resize(n);
  sleeper->resize(n);
  for (size_t j = 0; j < n; ++j) {
    (*rail)[j] = sum[j] / (2.0 * kPi * s_ref) + Hetenyi(EI(t), s_ref, xi[j]);
    (*sleeper)[j] = sum[n + j] / (2.0 * kPi * s_ref);
  }
}

LayeredRoots<double> Roots(const TrackParameters<double>& t, double v, Cx w) {
  return SolveLayeredRoots(t, v, Complex<double>::FromDouble(w));
}
Cx B(const LayeredRoots<double>& r,
     double xi,
     int n = 0,
     LayeredOutput out = LayeredOutput::kRail) {
  return ToStd(LayeredGreenDerivative(r, xi, n, out));
}

TEST(LayeredGreenFunction, DegreeLeadingCoefficientAndRootCount) {
  const double v = 40.0;
  const TrackParameters<double> two = ZhaiTwoLayer();
  const TrackParameters<double> three = ZhaiThreeLayer();
  const LayeredRoots<double> r2 = Roots(two, v, Cx(0.0, 2.0 * kPi * 30.0));
  const LayeredRoots<double> r3 = Roots(three, v, Cx(0.0, 2.0 * kPi * 30.0));
  ASSERT_TRUE(r2.valid);
  ASSERT_TRUE(r3.valid);
  EXPECT_EQ(r2.degree, 6);
  EXPECT_EQ(r3.degree, 8);
  // Reference sec. 1.2: 8.867e12 = EI m_s v^2, 2.513e19 = EI m_s m_b v^4.
  const Cx c6 = ToStd(r2.polynomials.characteristic[6]);
  const Cx c8 = ToStd(r3.polynomials.characteristic[8]);
  EXPECT_NEAR(c6.real() / (EI(two) * two.layers.m_sleeper * v * v), 1.0, 1e-14);
  EXPECT_NEAR(c6.real(), 8.867e12, 0.0005e12);
  EXPECT_NEAR(c8.real(), 2.513e19, 0.0005e19);
  // Two roots ahead; behind: the rail's two and the 2n mass-layer wake roots.
  EXPECT_EQ(r2.num_ahead, 2);
  EXPECT_EQ(r3.num_ahead, 2);
  // At v = 0 the degree drops to 4.
  const LayeredRoots<double> r0 = Roots(two, 0.0, Cx(0.0, 100.0));
  ASSERT_TRUE(r0.valid);
  EXPECT_EQ(r0.degree, 4);
}

TEST(LayeredGreenFunction, MatchesWavenumberIntegral) {
  const std::vector<double> xi = {0.0, 1.28, -2.56, 8.22};
  double worst = 0.0;
  for (const TrackParameters<double>& t : {ZhaiTwoLayer(), ZhaiThreeLayer()}) {
    for (double f : {5.0, 30.0, 66.7, 150.0}) {
      for (double v : {40.0, 90.0, 250.0}) {
        SCOPED_TRACE(::testing::Message()
                     << "layers " << MassLayerCount(t.foundation)
                     << ", f = " << f << ", v = " << v);
        const Cx w(-10.0, 2.0 * kPi * f);
        std::vector<Cx> rail, sleeper;
        FourierLayered(t, v, w, xi, &rail, &sleeper);
        const LayeredRoots<double> roots = Roots(t, v, w);
        ASSERT_TRUE(roots.valid);
        for (size_t j = 0; j < xi.size(); ++j) {
          const Cx b = B(roots, xi[j]);
          const Cx bs = B(roots, xi[j], 0, LayeredOutput::kSleeper);
          const double e_rail = std::abs(b - rail[j]) / std::abs(rail[j]);
          const double e_sleeper =
              std::abs(bs - sleeper[j]) / std::abs(sleeper[j]);
          EXPECT_LE(e_rail, 1e-8)
              << "xi = " << xi[j] << ": " << b << " vs " << rail[j];
          EXPECT_LE(e_sleeper, 1e-8)
              << "xi = " << xi[j] << ": " << bs << " vs " << sleeper[j];
          worst = std::max({worst, e_rail, e_sleeper});
        }
      }
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", worst);
  ::testing::Test::RecordProperty("max_relative_error", text);
}

TEST(LayeredGreenFunction, StaticLimitIsHetenyiWithSeriesStiffness) {
  const TrackParameters<double> t = ZhaiTwoLayer();
  const double s_e = t.layers.s_pad * t.layers.s_ballast /
                     (t.layers.s_pad + t.layers.s_ballast);
  // Reference sec. 1.2: 6.14988786e-9 m/N to all printed digits.
  EXPECT_NEAR(Hetenyi(EI(t), s_e, 0.0), 6.14988786e-9, 5e-17);
  // v = 0 is the degree-4 limit; v = 1e-9 m/s keeps the two wake roots
  // (|lambda| ~ 1e12 1/m) and must agree to the O(v k beta / s) motion term.
  for (double v : {0.0, 1e-9}) {
    SCOPED_TRACE(::testing::Message() << "v = " << v);
    const LayeredRoots<double> roots = Roots(t, v, Cx(0.0));
    ASSERT_TRUE(roots.valid);
    for (double xi : {0.0, 0.7, -1.9, 4.0}) {
      const double reference = Hetenyi(EI(t), s_e, xi);
      const double scale = Hetenyi(EI(t), s_e, 0.0);
      EXPECT_LE(std::abs(B(roots, xi) - reference), 1e-12 * scale)
          << "xi = " << xi;
      // The sleeper layer: the pad carries the rail's foundation force, so
      // w_s = w_r s_p / (s_p + s_b) in the static limit.
      const double sleeper =
          reference * t.layers.s_pad / (t.layers.s_pad + t.layers.s_ballast);
      EXPECT_LE(std::abs(B(roots, xi, 0, LayeredOutput::kSleeper) - sleeper),
                1e-12 * scale);
    }
  }
}

/// Closed-form v = 0 receptance of the wavenumber-domain equations,
/// EI kappa^4 - EI q^4 with q^4 = (rhoA omega^2 - Z(omega)) / EI:
/// B(xi) = (e^{-a1|xi|}/(2 a1) - e^{-a2|xi|}/(2 a2)) / (2 EI q^2),
/// a1 = sqrt(-q^2), a2 = sqrt(q^2) (Re > 0) (Thompson 2024, ch. 3 form).
Cx ClassicalReceptance(const TrackParameters<double>& t,
                       double omega,
                       double xi) {
  Cx rail, sleeper;
  // Z from the chain at kappa = 0: 1/rail = rhoA p^2 + Z with p = i omega.
  ChainReceptance(t, 0.0, Cx(0.0, omega), 0.0, &rail, &sleeper);
  const Cx Z = 1.0 / rail + t.rho * t.A * omega * omega;
  const Cx q2 = std::sqrt((t.rho * t.A * omega * omega - Z) / EI(t));
  const Cx a1 = std::sqrt(-q2);
  const Cx a2 = std::sqrt(q2);
  const double x = std::abs(xi);
  return (std::exp(-a1 * x) / (2.0 * a1) - std::exp(-a2 * x) / (2.0 * a2)) /
         (2.0 * EI(t) * q2);
}

TEST(LayeredGreenFunction, StandingLoadMatchesClassicalLayeredReceptance) {
  for (const TrackParameters<double>& t : {ZhaiTwoLayer(), ZhaiThreeLayer()}) {
    for (double f : {20.0, 89.6, 199.0, 500.0}) {
      const double omega = 2.0 * kPi * f;
      // v = 0 (the degree-4 limit) to rounding; small v > 0 continuously:
      // the difference is the O(v) Doppler term, linear in v (the wake
      // roots, whose residues vanish like v^7, add no jump).
      std::array<double, 3> error{};
      const std::array<double, 3> speeds{0.0, 1e-7, 1e-6};
      for (double xi : {0.0, 0.6, -3.0}) {
        const Cx ref = ClassicalReceptance(t, omega, xi);
        for (int k = 0; k < 3; ++k) {
          const LayeredRoots<double> roots =
              Roots(t, speeds[k], Cx(0.0, omega));
          ASSERT_TRUE(roots.valid);
          error[k] = std::abs(B(roots, xi) - ref) / std::abs(ref);
        }
        EXPECT_LE(error[0], 1e-12) << "f = " << f << ", xi = " << xi;
        if (xi != 0.0) {  // at xi = 0 the O(v) term vanishes by symmetry
          EXPECT_NEAR(error[2] / error[1], 10.0, 0.05)
              << "f = " << f << ", xi = " << xi;
        }
        EXPECT_LE(error[2], 1e-7) << "f = " << f << ", xi = " << xi;
      }
    }
  }
}

TEST(LayeredGreenFunction, MasslessSleeperIsWinklerWithSeriesStiffness) {
  // Proportional damping k/s = tau in both springs: the series is the Kelvin
  // element s_e (1 + tau p), so the limit is exactly today's Winkler track.
  TrackParameters<double> t = ZhaiTwoLayer();
  const double tau = 4e-4;
  t.layers.k_pad = tau * t.layers.s_pad;
  t.layers.k_ballast = tau * t.layers.s_ballast;
  t.layers.m_sleeper = 1e-6;
  TrackParameters<double> winkler = t;
  winkler.foundation = FoundationModel::kWinkler;
  winkler.s = t.layers.s_pad * t.layers.s_ballast /
              (t.layers.s_pad + t.layers.s_ballast);
  winkler.k = tau * winkler.s;
  for (double v : {0.0, 30.0, 80.0}) {
    for (Cx w : {Cx(0.0), Cx(0.0, 300.0), Cx(-20.0, 1200.0)}) {
      const LayeredRoots<double> roots = Roots(t, v, w);
      ASSERT_TRUE(roots.valid) << "v = " << v << ", w = " << w;
      for (double xi : {0.0, 1.1, -2.3}) {
        const Cx ref = GreenAt(winkler, v, w, xi);
        EXPECT_LE(std::abs(B(roots, xi) - ref) / std::abs(ref), 1e-8)
            << "v = " << v << ", w = " << w << ", xi = " << xi;
      }
    }
  }
}

TEST(LayeredGreenFunction, XiDerivativesJumpAndReceptanceMatrix) {
  const TrackParameters<double> t = ZhaiTwoLayer();
  const LayeredRoots<double> roots = Roots(t, 50.0, Cx(-5.0, 400.0));
  ASSERT_TRUE(roots.valid);
  // Fourth-order central differences of B^(n-1) give B^(n).
  const double h = 1e-3;
  for (double xi : {0.9, -1.7}) {
    for (int n = 1; n <= 4; ++n) {
      const Cx fd =
          (B(roots, xi - 2 * h, n - 1) - 8.0 * B(roots, xi - h, n - 1) +
           8.0 * B(roots, xi + h, n - 1) - B(roots, xi + 2 * h, n - 1)) /
          (12.0 * h);
      const Cx exact = B(roots, xi, n);
      EXPECT_LE(std::abs(exact - fd),
                1e-9 * std::abs(exact) + 1e-12 * std::abs(B(roots, 0.0)))
          << "xi = " << xi << ", n = " << n;
    }
  }
  // EI [B''']_{0-}^{0+} = 1 (the unit load); B, B', B'' are continuous.
  const double tiny = 1e-12;
  EXPECT_NEAR(std::abs(EI(t) * (B(roots, tiny, 3) - B(roots, -tiny, 3)) - 1.0),
              0.0,
              1e-9);
  for (int n = 0; n <= 2; ++n) {
    EXPECT_LE(std::abs(B(roots, tiny, n) - B(roots, -tiny, n)),
              1e-9 * std::abs(B(roots, tiny, n)) + 1e-20);
  }
  const std::array<double, 4> L{11.5, 9.0, -9.0, -11.5};
  const auto G = LayeredReceptanceMatrix(roots, L);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_EQ(ToStd(G[i][j]), B(roots, i == j ? 0.0 : L[i] - L[j]));
    }
  }
}

TEST(LayeredGreenFunction, AllRootsFoundAcrossSpeedsAndFrequencies) {
  // The jump conditions sum residues over all roots: EI [B''']_0 = 1 and
  // [B] = [B'] = [B''] = 0 fail if a root is missed, found twice or
  // inaccurate. From walking pace to 600 m/s (wake roots from 1e6 down to
  // ~1 1/m: the asymptotic starts or the companion fallback), 0-1 kHz.
  for (const TrackParameters<double>& t : {ZhaiTwoLayer(), ZhaiThreeLayer()}) {
    for (double v : {1e-3, 0.1, 1.0, 10.0, 100.0, 300.0, 600.0}) {
      for (double f : {0.0, 3.0, 47.0, 86.2, 246.9, 1000.0}) {
        const LayeredRoots<double> roots = Roots(t, v, Cx(-1.0, 2.0 * kPi * f));
        ASSERT_TRUE(roots.valid) << "v = " << v << ", f = " << f;
        EXPECT_EQ(roots.degree, 4 + 2 * MassLayerCount(t.foundation));
        const double tiny = 1e-13;
        EXPECT_NEAR(
            std::abs(EI(t) * (B(roots, tiny, 3) - B(roots, -tiny, 3)) - 1.0),
            0.0,
            1e-8)
            << "v = " << v << ", f = " << f;
        for (int n = 0; n <= 2; ++n) {
          // Scale beta^n |B(0)|, beta ~ 1 1/m (B' vanishes at v = 0).
          EXPECT_LE(std::abs(B(roots, tiny, n) - B(roots, -tiny, n)),
                    1e-8 * std::abs(B(roots, 0.0)))
              << "v = " << v << ", f = " << f << ", n = " << n;
        }
      }
    }
  }
}

TEST(LayeredGreenFunction, SignSelectionAbscissaOfThePublishedTwoLayerSet) {
  const TrackParameters<double> t = ZhaiTwoLayer();
  const LayeredSelection sel = LayeredSignSelection(t);
  // Independent numpy scan (reference script, not in the repository):
  // -62.0518 1/s at kappa = 1.2349 1/m; the issue quotes "about -62".
  EXPECT_NEAR(sel.abscissa, -62.0518, 1e-3);
  EXPECT_NEAR(sel.kappa, 1.2349, 2e-3);
  EXPECT_DOUBLE_EQ(sel.p.real(), sel.abscissa);
  // At w = p + i v kappa the wave e^{i kappa xi} is free: the chain
  // receptance is singular there.
  const double v = 40.0;
  const Cx w_star = sel.p + Cx(0.0, v * sel.kappa);
  Cx rail, sleeper;
  ChainReceptance(t, v, w_star, sel.kappa, &rail, &sleeper);
  EXPECT_GT(std::abs(rail), 1e6 * Hetenyi(EI(t), 1e8, 0.0));
  // Right of the abscissa the split is 2 + 4; just left of it on that line
  // one root has crossed Re lambda = 0.
  EXPECT_TRUE(Roots(t, v, w_star + 0.5).valid);
  EXPECT_NE(Roots(t, v, w_star - 0.5).num_ahead, 2);
  // Elsewhere on Re w = abscissa + 0.5 the roots stay valid.
  for (double im : {0.0, 200.0, 800.0, -500.0}) {
    EXPECT_TRUE(Roots(t, v, Cx(sel.abscissa + 0.5, im)).valid) << im;
  }
}

TEST(LayeredGreenFunction, ClosePairTaylorFormIsTheDividedDifference) {
  // Two roots of the ahead set moved to within 2e-3 of each other: there the
  // plain residue sum is still accurate to ~eps / 2e-3 and the Taylor form's
  // truncation is O(h^6), so both must agree; also for Jets' value part.
  const TrackParameters<double> t = ZhaiTwoLayer();
  LayeredRoots<double> roots = Roots(t, 40.0, Cx(0.0, 300.0));
  ASSERT_TRUE(roots.valid);
  const Cx l0 = ToStd(roots.lambda[0]);
  for (double gap : {2e-3, 1.5e-3}) {
    roots.lambda[1] = Complex<double>::FromDouble(l0 * (1.0 + gap));
    for (int n = 0; n <= 4; ++n) {
      for (double xi : {0.0, 0.8}) {
        const Cx plain = ToStd(
            layered_internal::Residue(roots, roots.polynomials.rail, 0, xi, n) +
            layered_internal::Residue(roots, roots.polynomials.rail, 1, xi, n));
        const Cx taylor = ToStd(layered_internal::ClosePairSum(
            roots, roots.polynomials.rail, 0, 1, xi, n));
        EXPECT_LE(std::abs(taylor - plain), 1e-10 * std::abs(plain))
            << "gap " << gap << ", n = " << n << ", xi = " << xi;
      }
    }
  }
  // Below kCloseRatio LayeredGreenDerivative takes the Taylor form and stays
  // continuous with the plain sum just above it.
  roots.lambda[1] = Complex<double>::FromDouble(l0 * (1.0 + 1.01e-3));
  layered_internal::ComputeResidues(&roots);
  const Cx above = B(roots, 0.5);
  roots.lambda[1] = Complex<double>::FromDouble(l0 * (1.0 + 0.99e-3));
  layered_internal::ComputeResidues(&roots);
  const Cx below = B(roots, 0.5);
  EXPECT_LE(std::abs(above - below), 1e-4 * std::abs(above));
}

using Jet = ceres::Jet<double, 9>;
enum Lane { kSp, kKp, kMs, kSb, kKb, kV, kReW, kImW, kXi, kLanes };

Cx GreenOf(const std::array<double, kLanes>& x,
           const TrackParameters<double>& base) {
  TrackParameters<double> t = base;
  t.layers.s_pad = x[kSp];
  t.layers.k_pad = x[kKp];
  t.layers.m_sleeper = x[kMs];
  t.layers.s_ballast = x[kSb];
  t.layers.k_ballast = x[kKb];
  return LayeredGreenAt(t, x[kV], Cx(x[kReW], x[kImW]), x[kXi]);
}

TEST(LayeredGreenFunction, JetDerivativesMatchCentralDifferences) {
  for (const TrackParameters<double>& base :
       {ZhaiTwoLayer(), ZhaiThreeLayer()}) {
    for (double xi : {0.0, 1.3, -0.8}) {
      std::array<double, kLanes> x{base.layers.s_pad,
                                   base.layers.k_pad,
                                   base.layers.m_sleeper,
                                   base.layers.s_ballast,
                                   base.layers.k_ballast,
                                   45.0,
                                   -15.0,
                                   500.0,
                                   xi};
      TrackParameters<Jet> t =
          CastTrack<Jet>(base, [](double value) { return Jet(value); });
      t.layers.s_pad = Jet(x[kSp], kSp);
      t.layers.k_pad = Jet(x[kKp], kKp);
      t.layers.m_sleeper = Jet(x[kMs], kMs);
      t.layers.s_ballast = Jet(x[kSb], kSb);
      t.layers.k_ballast = Jet(x[kKb], kKb);
      const LayeredRoots<Jet> roots = SolveLayeredRoots(
          t,
          Jet(x[kV], kV),
          Complex<Jet>(Jet(x[kReW], kReW), Jet(x[kImW], kImW)));
      ASSERT_TRUE(roots.valid);
      const Complex<Jet> g = LayeredGreenDerivative(roots, Jet(x[kXi], kXi), 0);
      const Cx value = GreenOf(x, base);
      EXPECT_LE(std::abs(ToStd(g) - value), 1e-12 * std::abs(value));
      for (int lane = 0; lane < kLanes; ++lane) {
        const double h = 1e-5 * std::max(std::abs(x[lane]), 1.0);
        std::array<double, kLanes> plus = x, minus = x;
        plus[lane] += h;
        minus[lane] -= h;
        const Cx fd = (GreenOf(plus, base) - GreenOf(minus, base)) / (2.0 * h);
        const Cx jet(g.re.v[lane], g.im.v[lane]);
        const double scale = std::abs(value) / std::max(std::abs(x[lane]), 1.0);
        EXPECT_LE(std::abs(jet - fd), 1e-6 * std::max(std::abs(fd), scale))
            << "lane " << lane << ", xi = " << xi << ": jet " << jet << ", fd "
            << fd;
      }
    }
  }
}

}  // namespace layered_green_function_test
}  // namespace railid
