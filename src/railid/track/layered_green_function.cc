// SPDX-License-Identifier: MIT
// Roots of the layered characteristic polynomial in double, the sign-selection
// abscissa, and the double instantiations (docs/green-function.md, "Layered
// track").
#include "railid/track/layered_green_function.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/Polynomials>

#include "railid/core/check.h"
#include "railid/track/quartic.h"

namespace railid {

template LayeredRoots<double> SolveLayeredRoots<double>(
    const TrackParameters<double>&, const double&, const Complex<double>&);
template Complex<double> LayeredGreenDerivative<double>(
    const LayeredRoots<double>&, const double&, int, LayeredOutput);
template std::array<std::array<Complex<double>, 4>, 4>
LayeredReceptanceMatrix<double>(const LayeredRoots<double>&,
                                const std::array<double, 4>&);

namespace layered_internal {
namespace {

using Cx = std::complex<double>;
using Roots = std::array<Cx, kMaxLayeredDegree>;
using Coefficients = std::array<Cx, kMaxLayeredDegree + 1>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Aberth sweeps from the asymptotic starts (they usually need 3 to 6).
constexpr int kMaxSweeps = 40;
// Relative step below which the Aberth iteration stops.
constexpr double kConverged = 1e-9;
// Wake roots beyond this multiple of beta are dropped (v treated as 0): their
// residues vanish like v^7 and e^{lambda xi} underflows for |xi| > 1e-18 m.
constexpr double kWakeLimit = 1e20;

void Evaluate(const Coefficients& c, int degree, const Cx& z, Cx* p, Cx* dp) {
  Cx value = c[degree];
  Cx slope(0.0);
  for (int n = degree - 1; n >= 0; --n) {
    slope = slope * z + value;
    value = value * z + c[n];
  }
  *p = value;
  *dp = slope;
}

double BackwardError(const Coefficients& c, int degree, const Cx& z) {
  Cx p, dp;
  Evaluate(c, degree, z, &p, &dp);
  // |x| as sqrt(norm): no hypot (the values are far from overflow).
  const auto abs = [](const Cx& x) { return std::sqrt(std::norm(x)); };
  const double r = abs(z);
  double den = abs(c[degree]);
  for (int n = degree - 1; n >= 0; --n) den = den * r + abs(c[n]);
  return den > 0.0 ? abs(p) / den : 0.0;
}

double WorstBackwardError(const Coefficients& c, int degree, const Roots& z) {
  double worst = 0.0;
  for (int j = 0; j < degree; ++j) {
    const double eta = BackwardError(c, degree, z[j]);
    if (!std::isfinite(z[j].real()) || !std::isfinite(z[j].imag()) ||
        !std::isfinite(eta)) {
      return std::numeric_limits<double>::infinity();
    }
    worst = std::max(worst, eta);
  }
  return worst;
}

// Aberth-Ehrlich sweeps z_j -= N_j / (1 - N_j sum_{k != j} 1/(z_j - z_k)),
// N_j = p/p'(z_j) (Newton on p / prod_{k != j}(z - z_k): estimates repel, so
// two cannot settle on one root). With `guarded`, a step is kept only when
// |p| decreases (polishing); otherwise every step is taken (the starts may be
// far). Stops when no root moves by more than a few ulps.
// a / b without the C99 Annex G special cases of std::complex division (the
// operands here are finite and far from overflow: |lambda| <= kWakeLimit).
Cx Divide(const Cx& a, const Cx& b) { return a * std::conj(b) / std::norm(b); }

void Aberth(const Coefficients& c, int degree, bool guarded, Roots* z) {
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double moved = 0.0;  // largest |step|^2 / |z|^2 of the sweep
    for (int j = 0; j < degree; ++j) {
      Cx p, dp;
      Evaluate(c, degree, (*z)[j], &p, &dp);
      if (p == Cx(0.0)) continue;
      Cx repulsion(0.0);
      for (int k = 0; k < degree; ++k) {
        if (k != j && (*z)[j] != (*z)[k]) {
          repulsion += Divide(Cx(1.0), (*z)[j] - (*z)[k]);
        }
      }
      const Cx den = dp - p * repulsion;
      if (den == Cx(0.0)) continue;
      const Cx step = Divide(p, den);
      const Cx candidate = (*z)[j] - step;
      if (guarded) {
        Cx p_new, dp_new;
        Evaluate(c, degree, candidate, &p_new, &dp_new);
        if (!(std::norm(p_new) < std::norm(p))) continue;
      }
      moved = std::max(moved,
                       std::norm(step) / std::max(std::norm(candidate), kEps));
      (*z)[j] = candidate;
    }
    // Cubic convergence: after a step of 1e-9 the error is far below eps
    // (and SolveLayeredRoots adds a Newton step).
    if (moved <= kConverged * kConverged) break;
  }
}

// Roots from the balanced companion matrix of the monic polynomial in
// y = x / rho, rho = 2^e of a Fujiwara-type bound (exact scaling).
Roots Companion(const Coefficients& c, int degree) {
  double bound = 0.0;
  for (int n = 0; n < degree; ++n) {
    bound = std::max(bound,
                     std::pow(std::abs(c[n] / c[degree]), 1.0 / (degree - n)));
  }
  int exponent = 0;
  std::frexp(bound > 0.0 ? bound : 1.0, &exponent);
  Eigen::VectorXcd poly(degree + 1);
  for (int n = 0; n < degree; ++n) {
    const Cx a = c[n] / c[degree];
    poly(n) = Cx(std::ldexp(a.real(), -(degree - n) * exponent),
                 std::ldexp(a.imag(), -(degree - n) * exponent));
  }
  poly(degree) = Cx(1.0);
  Eigen::PolynomialSolver<Cx, Eigen::Dynamic> solver(poly);
  Roots z{};
  for (int j = 0; j < degree; ++j) {
    const Cx y = solver.roots()(j);
    z[j] = Cx(std::ldexp(y.real(), exponent), std::ldexp(y.imag(), exponent));
  }
  return z;
}

// The mass-layer resonances p_N: roots in p of the cofactor of the rail (the
// clamped-rail layer determinant), N = m_s p^2 + K_p + K_b for two layers,
// N Z_b - K_b^2 for three.
std::array<Cx, 4> MassLayerResonances(const TrackParameters<double>& track,
                                      int layers) {
  // The rail numerator with v = -1, w = 0 is that polynomial in lambda = p.
  const LayeredPolynomials<double> poly =
      BuildLayeredPolynomials(track, -1.0, Complex<double>(0.0));
  std::array<Cx, 4> p{};
  if (layers == 1) {
    const Cx a = ToStd(poly.rail[2]);
    const Cx b = ToStd(poly.rail[1]);
    const Cx c = ToStd(poly.rail[0]);
    const Cx d = std::sqrt(b * b - 4.0 * a * c);
    const Cx q = -0.5 * (b + (std::real(std::conj(b) * d) >= 0.0 ? d : -d));
    p[0] = q / a;
    p[1] = c / q;
    return p;
  }
  std::array<Cx, 5> quartic;
  for (int n = 0; n <= 4; ++n) quartic[n] = ToStd(poly.rail[n]);
  return SolveQuartic(quartic).roots;
}

// Starts from the v -> 0 asymptotics: the four roots of the static-frame
// quartic EI M lambda^4 + P(0) = 0 at p = w, and the wake roots
// lambda = (w - p_N) / v. Returns the number of starts: 4 + 2n, or 4 when
// v = 0 or the wake lies beyond kWakeLimit (*drop_wake: the degree-4 limit),
// or 0 when the asymptotics are degenerate (M(w) = 0: companion instead).
int AsymptoticStarts(const TrackParameters<double>& track,
                     double v,
                     const Cx& w,
                     const Coefficients& c,
                     const Cx& rail_at_zero,
                     int layers,
                     Roots* z,
                     bool* drop_wake) {
  *drop_wake = v == 0.0;
  // At lambda = 0, p = w for every v: P(0) = c[0], and the v = 0 quartic's
  // leading coefficient is EI M(w), M(w) the rail numerator at lambda = 0.
  const Cx lead = track.E * track.I * rail_at_zero;
  if (lead == Cx(0.0)) return 0;
  const Cx root = std::pow(-c[0] / lead, 0.25);
  const Cx i(0.0, 1.0);
  (*z)[0] = root;
  (*z)[1] = i * root;
  (*z)[2] = -root;
  (*z)[3] = -i * root;
  if (v == 0.0) return 4;
  const std::array<Cx, 4> p = MassLayerResonances(track, layers);
  const double scale = std::max(std::abs(root), kEps);
  for (int j = 0; j < 2 * layers; ++j) {
    (*z)[4 + j] = (w - p[j]) / v;
    const double size = std::abs((*z)[4 + j]);
    if (!std::isfinite(size)) return 0;
    if (size > kWakeLimit * scale) *drop_wake = true;
  }
  return *drop_wake ? 4 : 4 + 2 * layers;
}

}  // namespace

double SolveLayeredDouble(
    const TrackParameters<double>& track,
    double v,
    std::complex<double> w,
    const LambdaPolynomial<double>& c_in,
    std::complex<double> rail_at_zero,
    int degree,
    std::array<std::complex<double>, kMaxLayeredDegree>* roots,
    int* count) {
  Coefficients c;
  for (int n = 0; n <= kMaxLayeredDegree; ++n) c[n] = ToStd(c_in[n]);
  for (const Cx& cn : c) {
    RAILID_CHECK(std::isfinite(cn.real()) && std::isfinite(cn.imag()),
                 "non-finite layered-track coefficient " << cn);
  }
  const int layers = (degree - 4) / 2;
  Roots z{};
  bool drop_wake = false;
  const int starts =
      AsymptoticStarts(track, v, w, c, rail_at_zero, layers, &z, &drop_wake);
  // v = 0 (exactly zero upper coefficients) or a wake beyond kWakeLimit: the
  // degree-4 limit.
  const int n = drop_wake ? 4 : degree;
  for (int k = n + 1; k <= kMaxLayeredDegree; ++k) c[k] = Cx(0.0);
  double eta = std::numeric_limits<double>::infinity();
  *count = n;
  if (c[n] == Cx(0.0)) {  // M(w) = 0 at v = 0: an anti-resonance, no roots
    roots->fill(Cx(0.0));
    return eta;
  }
  if (starts == n) {
    Aberth(c, n, false, &z);
    eta = WorstBackwardError(c, n, z);
  }
  if (!(eta <= kMaxBackwardError)) {
    Roots fallback = Companion(c, n);
    Aberth(c, n, true, &fallback);
    const double fallback_eta = WorstBackwardError(c, n, fallback);
    if (fallback_eta < eta || !std::isfinite(eta)) {
      z = fallback;
      eta = fallback_eta;
    }
  }
  *roots = z;
  *count = n;
  return eta;
}

}  // namespace layered_internal

LayeredSelection LayeredSignSelection(const TrackParameters<double>& track) {
  using Cx = std::complex<double>;
  // D(p, kappa) = P_{E=0}(p) + EI kappa^4 M(p): the layered polynomial with
  // v = -1, w = 0 is a polynomial in lambda = p, and EI kappa^4 enters A
  // additively, i.e. P by EI kappa^4 times the rail numerator M.
  TrackParameters<double> massless = track;
  massless.E = 0.0;
  const LayeredPolynomials<double> poly =
      BuildLayeredPolynomials(massless, -1.0, Complex<double>(0.0));
  const double EI = track.E * track.I;
  const int degree = 2 + poly.degree - 4;  // rhoA p^2 times M: 2 + 2n
  auto least_damped = [&](double kappa, Cx* p_max) {
    const double stiffness = EI * std::pow(kappa, 4);
    Eigen::VectorXcd c(degree + 1);
    for (int n = 0; n <= degree; ++n) {
      c(n) = ToStd(poly.characteristic[n]) + stiffness * ToStd(poly.rail[n]);
    }
    Eigen::PolynomialSolver<Cx, Eigen::Dynamic> solver(c);
    double best = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < degree; ++j) {
      const Cx p = solver.roots()(j);
      if (p.real() > best) {
        best = p.real();
        *p_max = p;
      }
    }
    return best;
  };
  const double s_series = track.layers.s_pad * track.layers.s_ballast /
                          (track.layers.s_pad + track.layers.s_ballast);
  const double beta = std::pow(s_series / EI, 0.25);
  // Coarse scan of kappa / beta in {0} and [1e-3, 1e2] (log), then a golden
  // section on the best bracket.
  constexpr int kScan = 500;
  std::array<double, kScan + 1> t{};
  for (int i = 1; i <= kScan; ++i) {
    t[i] = beta * std::pow(10.0, -3.0 + 5.0 * (i - 1) / (kScan - 1));
  }
  int best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  Cx p;
  for (int i = 0; i <= kScan; ++i) {
    const double value = least_damped(t[i], &p);
    if (value > best_value) {
      best_value = value;
      best = i;
    }
  }
  double lo = t[std::max(best - 1, 0)];
  double hi = t[std::min(best + 1, kScan)];
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 100 && hi - lo > 1e-14 * hi; ++it) {
    const double a = hi - golden * (hi - lo);
    const double b = lo + golden * (hi - lo);
    if (least_damped(a, &p) > least_damped(b, &p)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  LayeredSelection out;
  out.kappa = 0.5 * (lo + hi);
  out.abscissa = least_damped(out.kappa, &out.p);
  if (best_value > out.abscissa) {  // the scan's end point itself
    out.kappa = t[best];
    out.abscissa = least_damped(out.kappa, &out.p);
  }
  return out;
}

std::complex<double> LayeredGreenAt(const TrackParameters<double>& track,
                                    double v,
                                    std::complex<double> w,
                                    double xi) {
  const LayeredRoots<double> roots =
      SolveLayeredRoots(track, v, Complex<double>::FromDouble(w));
  RAILID_CHECK(roots.valid,
               "layered track roots invalid at v = " << v << ", w = " << w);
  return ToStd(LayeredGreenDerivative(roots, xi, 0));
}

}  // namespace railid
