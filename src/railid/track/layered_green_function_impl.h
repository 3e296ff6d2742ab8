// SPDX-License-Identifier: MIT
// Template definitions for railid/track/layered_green_function.h (included at
// its end; do not include directly). docs/green-function.md, "Layered track".
#ifndef RAILID_TRACK_LAYERED_GREEN_FUNCTION_IMPL_H_
#define RAILID_TRACK_LAYERED_GREEN_FUNCTION_IMPL_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <utility>

#include "railid/core/check.h"
#include "railid/core/complex.h"
#include "railid/track/green_function.h"
#include "railid/track/layered_polynomial.h"

namespace railid {
namespace layered_internal {

/// Roots of the selected set closer than this fraction of their size are
/// summed as a divided difference (as the Winkler path, kCloseRootRatio).
inline constexpr double kCloseRatio = track_internal::kCloseRootRatio;
/// Largest backward error |P(lambda)| / sum |c_n| |lambda|^n accepted for a
/// converged root in double.
inline constexpr double kMaxBackwardError = 1e-11;

/// Whether a and b are closer than kCloseRatio max(|a|, |b|) (squared norms:
/// no hypot on the hot path).
inline bool Close(const std::complex<double>& a,
                  const std::complex<double>& b) {
  return std::norm(a - b) <
         kCloseRatio * kCloseRatio * std::max(std::norm(a), std::norm(b));
}

/// The value parts of a T-typed track.
template <typename T>
TrackParameters<double> ValueTrack(const TrackParameters<T>& t) {
  return CastTrack<double>(
      t, [](const T& x) { return track_internal::ValueOf(x); });
}

/// Coefficients of c(m + e) in e up to e^(K-1) (Taylor shift by Horner).
template <typename T, int K>
std::array<Complex<T>, K> ShiftedCoefficients(const LambdaPolynomial<T>& c,
                                              const Complex<T>& m) {
  LambdaPolynomial<T> b = c;
  for (int i = 0; i < K && i < kMaxLayeredDegree; ++i) {
    for (int j = kMaxLayeredDegree - 1; j >= i; --j) b[j] += m * b[j + 1];
  }
  std::array<Complex<T>, K> out;
  for (int i = 0; i < K; ++i) out[i] = b[i];
  return out;
}

/// num(lambda_j) / P'(lambda_j), P'(lambda_j) = c_d prod_{k != j}
/// (lambda_j - lambda_k).
template <typename T>
Complex<T> ResidueFactor(const LayeredRoots<T>& roots,
                         const LambdaPolynomial<T>& num,
                         int j) {
  const Complex<T>& l = roots.lambda[j];
  Complex<T> den = roots.polynomials.characteristic[roots.degree];
  for (int k = 0; k < roots.degree; ++k) {
    if (k != j) den = den * (l - roots.lambda[k]);
  }
  Complex<T> value, slope;
  EvaluatePolynomial(num, l, &value, &slope);
  return value / den;
}

/// Fills rail_residue and sleeper_residue from the roots (again after any
/// change of them).
template <typename T>
void ComputeResidues(LayeredRoots<T>* roots) {
  for (int j = 0; j < roots->degree; ++j) {
    roots->rail_residue[j] = ResidueFactor(*roots, roots->polynomials.rail, j);
    roots->sleeper_residue[j] =
        ResidueFactor(*roots, roots->polynomials.sleeper, j);
  }
}

/// One residue term lambda^n e^{lambda xi} num(lambda) / P'(lambda) (the
/// plain form, recomputed from the roots).
template <typename T>
Complex<T> Residue(const LayeredRoots<T>& roots,
                   const LambdaPolynomial<T>& num,
                   int j,
                   const T& xi,
                   int n) {
  const Complex<T>& l = roots.lambda[j];
  return Exp(l * xi) * track_internal::Power(l, n) *
         ResidueFactor(roots, num, j);
}

/// The pair sum g[la, lb] of g(l) = l^n e^{l xi} num(l) / (c_d prod_{k not
/// in {a, b}} (l - lambda_k)) for close la, lb: g'(m) + g'''(m) h^2/24 +
/// g^(5)(m) h^4/1920, m the midpoint, h = la - lb (as track_internal::PairSum).
template <typename T>
Complex<T> ClosePairSum(const LayeredRoots<T>& roots,
                        const LambdaPolynomial<T>& num,
                        int a,
                        int b,
                        const T& xi,
                        int n) {
  constexpr int kOrder = 6;
  using Series = track_internal::Taylor<T, kOrder>;
  const Complex<T> m = (roots.lambda[a] + roots.lambda[b]) * T(0.5);
  const Complex<T> h = roots.lambda[a] - roots.lambda[b];
  Series g;
  g.c = ShiftedCoefficients<T, kOrder>(num, m);
  Series linear;
  linear.c[0] = m;
  linear.c[1] = Complex<T>(T(1.0));
  for (int i = 0; i < n; ++i) g = g * linear;
  Series exponential;
  exponential.c[0] = Exp(m * xi);
  for (int k = 1; k < kOrder; ++k) {
    exponential.c[k] = exponential.c[k - 1] * (xi / T(double(k)));
  }
  g = g * exponential;
  for (int k = 0; k < roots.degree; ++k) {
    if (k == a || k == b) continue;
    Series r;
    const Complex<T> inv = Complex<T>(T(1.0)) / (m - roots.lambda[k]);
    r.c[0] = inv;
    for (int i = 1; i < kOrder; ++i) r.c[i] = -(r.c[i - 1] * inv);
    g = g * r;
  }
  const Complex<T> q = (h * h) * T(0.25);
  return (g.c[1] + g.c[3] * q + g.c[5] * (q * q)) /
         roots.polynomials.characteristic[roots.degree];
}

}  // namespace layered_internal

template <typename T>
LayeredRoots<T> SolveLayeredRoots(const TrackParameters<T>& track,
                                  const T& v,
                                  const Complex<T>& w) {
  using Cx = std::complex<double>;
  using track_internal::ValueOf;
  LayeredRoots<T> roots;
  roots.polynomials = BuildLayeredPolynomials(track, v, w);
  LambdaPolynomial<double> c0;
  for (int n = 0; n <= kMaxLayeredDegree; ++n) {
    c0[n] =
        Complex<double>::FromDouble(ToStd(roots.polynomials.characteristic[n]));
  }
  const TrackParameters<double> t0 = layered_internal::ValueTrack(track);
  std::array<Cx, kMaxLayeredDegree> r0;
  int count = 0;
  const double eta =
      layered_internal::SolveLayeredDouble(t0,
                                           ValueOf(v),
                                           ToStd(w),
                                           c0,
                                           ToStd(roots.polynomials.rail[0]),
                                           roots.polynomials.degree,
                                           &r0,
                                           &count);
  for (int j = 1; j < count; ++j) {  // by Re lambda: the ahead set first
    for (int i = j; i > 0 && r0[i].real() < r0[i - 1].real(); --i) {
      std::swap(r0[i], r0[i - 1]);
    }
  }
  roots.degree = count;
  roots.num_ahead = 0;
  // The scale below which a root counts as lambda -> 0: Hetenyi's beta of the
  // series pad-ballast stiffness.
  const double s_series = t0.layers.s_pad * t0.layers.s_ballast /
                          (t0.layers.s_pad + t0.layers.s_ballast);
  const double beta = std::pow(s_series / (4.0 * t0.E * t0.I), 0.25);
  bool on_axis = false;
  for (int j = 0; j < count; ++j) {
    if (r0[j].real() < 0.0) ++roots.num_ahead;
    const double scale = std::sqrt(std::max(std::norm(r0[j]), beta * beta));
    if (!(std::abs(r0[j].real()) >
          track_internal::kImagAxisTolerance * scale)) {
      on_axis = true;
    }
  }
  // One Newton step in T on P (implicit function theorem for Jets, final
  // polish for double); inside a close pair only the derivative part is
  // kept, as in PolishTrackRoots.
  for (int j = 0; j < count; ++j) {
    const Complex<T> l0 = Complex<T>::FromDouble(r0[j]);
    Complex<T> value, slope;
    EvaluatePolynomial(roots.polynomials.characteristic, l0, &value, &slope);
    if (ToStd(slope) == Cx(0.0)) {
      roots.lambda[j] = l0;
      continue;
    }
    Complex<T> step = value / slope;
    bool close = false;
    for (int i = 0; i < count; ++i) {
      if (i != j && layered_internal::Close(r0[j], r0[i])) {
        close = true;
      }
    }
    if (close) {
      step.re -= T(ValueOf(step.re));
      step.im -= T(ValueOf(step.im));
    }
    roots.lambda[j] = l0 - step;
  }
  roots.valid = !on_axis && roots.num_ahead == 2 &&
                eta <= layered_internal::kMaxBackwardError;
  layered_internal::ComputeResidues(&roots);
  return roots;
}

template <typename T>
Complex<T> LayeredGreenDerivative(const LayeredRoots<T>& roots,
                                  const T& xi,
                                  int n,
                                  LayeredOutput output) {
  using track_internal::ValueOf;
  RAILID_CHECK(n >= 0, "derivative order n = " << n);
  RAILID_CHECK(roots.valid, "layered Green's function from invalid roots");
  const LambdaPolynomial<T>& num = output == LayeredOutput::kRail
                                       ? roots.polynomials.rail
                                       : roots.polynomials.sleeper;
  const auto& residue = output == LayeredOutput::kRail ? roots.rail_residue
                                                       : roots.sleeper_residue;
  // sigma_j H(sigma_j xi): the ahead set (sigma = +1) for xi >= 0, the behind
  // set (sigma = -1) for xi < 0; only these exponentials are formed.
  const bool ahead = ValueOf(xi) >= 0.0;
  const int begin = ahead ? 0 : roots.num_ahead;
  const int end = ahead ? roots.num_ahead : roots.degree;
  std::array<bool, kMaxLayeredDegree> done{};
  Complex<T> sum(T(0.0));
  for (int j = begin; j < end; ++j) {
    if (done[j]) continue;
    int partner = -1;
    const std::complex<double> lj = ToStd(roots.lambda[j]);
    for (int k = j + 1; k < end && partner < 0; ++k) {
      const std::complex<double> lk = ToStd(roots.lambda[k]);
      if (!done[k] && layered_internal::Close(lj, lk)) {
        partner = k;
      }
    }
    if (partner >= 0) {
      sum += layered_internal::ClosePairSum(roots, num, j, partner, xi, n);
      done[partner] = true;
    } else {
      const Complex<T>& l = roots.lambda[j];
      sum += Exp(l * xi) * track_internal::Power(l, n) * residue[j];
    }
    done[j] = true;
  }
  return ahead ? sum : -sum;
}

template <typename T>
std::array<std::array<Complex<T>, 4>, 4> LayeredReceptanceMatrix(
    const LayeredRoots<T>& roots, const std::array<T, 4>& L) {
  std::array<std::array<Complex<T>, 4>, 4> G;
  const Complex<T> at_load = LayeredGreenDerivative(roots, T(0.0), 0);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      G[i][j] =
          i == j ? at_load : LayeredGreenDerivative(roots, T(L[i] - L[j]), 0);
    }
  }
  return G;
}

// Instantiated for double in layered_green_function.cc.
extern template LayeredRoots<double> SolveLayeredRoots<double>(
    const TrackParameters<double>&, const double&, const Complex<double>&);
extern template Complex<double> LayeredGreenDerivative<double>(
    const LayeredRoots<double>&, const double&, int, LayeredOutput);
extern template std::array<std::array<Complex<double>, 4>, 4>
LayeredReceptanceMatrix<double>(const LayeredRoots<double>&,
                                const std::array<double, 4>&);

}  // namespace railid

#endif  // RAILID_TRACK_LAYERED_GREEN_FUNCTION_IMPL_H_
