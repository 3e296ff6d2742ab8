// SPDX-License-Identifier: MIT
// The characteristic polynomial of the layered track in the moving frame
// (issue 17; docs/green-function.md, "Layered track"). A wave
// e^{lambda xi + w t}, xi = x - v t, has the time derivative p = w - v lambda,
// so every layer's dynamic stiffness is a polynomial in lambda:
//
//   K_p = s_pad + k_pad p,  K_b = s_ballast + k_ballast p,
//   K_f = s_subgrade + k_subgrade p,
//   A = EI lambda^4 + rhoA p^2 + K_p,  N = m_sleeper p^2 + K_p + K_b,
//   two layers:   P6 = A N - K_p^2,            rail numerator N,
//                 sleeper numerator K_p;
//   three layers: Z_b = m_ballast p^2 + K_b + K_f, M = N Z_b - K_b^2,
//                 P8 = A M - K_p^2 Z_b,         rail numerator M,
//                 sleeper numerator K_p Z_b.
//
// The numerators are the cofactors of the tridiagonal layer matrix (Knothe and
// Grassie 1993 for the layered receptance; Sheng, Jones and Thompson 2004 for
// the moving-frame form). All coefficients are built exactly in T, so
// ceres::Jet derivatives flow through them.
#ifndef RAILID_TRACK_LAYERED_POLYNOMIAL_H_
#define RAILID_TRACK_LAYERED_POLYNOMIAL_H_

#include <array>

#include "railid/core/check.h"
#include "railid/core/complex.h"
#include "railid/params/parameters.h"

namespace railid {

/// Largest degree of the layered characteristic polynomial (three layers).
inline constexpr int kMaxLayeredDegree = 8;

/// A polynomial in lambda, c[n] the coefficient of lambda^n (unused entries
/// zero).
template <typename T>
using LambdaPolynomial = std::array<Complex<T>, kMaxLayeredDegree + 1>;

/// The polynomials of the layered track at speed v and frequency w.
template <typename T>
struct LayeredPolynomials {
  LambdaPolynomial<T> characteristic;  ///< P(lambda) [N/m^2 per unit]
  LambdaPolynomial<T> rail;            ///< numerator of B (rail deflection)
  LambdaPolynomial<T> sleeper;         ///< numerator of B_s (sleeper layer)
  int degree = 0;  ///< nominal degree 4 + 2 (mass layers); 4 at v = 0
};

namespace layered_internal {

template <typename T>
LambdaPolynomial<T> Multiply(const LambdaPolynomial<T>& a,
                             const LambdaPolynomial<T>& b) {
  LambdaPolynomial<T> out;
  for (int i = 0; i <= kMaxLayeredDegree; ++i) {
    for (int j = 0; i + j <= kMaxLayeredDegree; ++j) {
      out[i + j] += a[i] * b[j];
    }
  }
  return out;
}

template <typename T>
LambdaPolynomial<T> Add(const LambdaPolynomial<T>& a,
                        const LambdaPolynomial<T>& b,
                        const T& b_sign) {
  LambdaPolynomial<T> out;
  for (int i = 0; i <= kMaxLayeredDegree; ++i) out[i] = a[i] + b_sign * b[i];
  return out;
}

/// s + k p with p = w - v lambda: [s + k w, -k v].
template <typename T>
LambdaPolynomial<T> Kelvin(const T& s,
                           const T& k,
                           const T& v,
                           const Complex<T>& w) {
  LambdaPolynomial<T> out;
  out[0] = Complex<T>(s) + k * w;
  out[1] = Complex<T>(-(k * v));
  return out;
}

/// m p^2 = m (w^2 - 2 w v lambda + v^2 lambda^2).
template <typename T>
LambdaPolynomial<T> Inertia(const T& m, const T& v, const Complex<T>& w) {
  LambdaPolynomial<T> out;
  out[0] = m * (w * w);
  out[1] = -((T(2.0) * m * v) * w);
  out[2] = Complex<T>(m * v * v);
  return out;
}

}  // namespace layered_internal

/// P, the rail and sleeper numerators for a layered `track` (foundation
/// kTwoLayer or kThreeLayer; RAILID_CHECKed) at v [m/s], w [1/s].
template <typename T>
LayeredPolynomials<T> BuildLayeredPolynomials(const TrackParameters<T>& track,
                                              const T& v,
                                              const Complex<T>& w) {
  using namespace layered_internal;  // NOLINT: local polynomial algebra
  const int layers = MassLayerCount(track.foundation);
  RAILID_CHECK(layers >= 1, "BuildLayeredPolynomials needs a layered track");
  const FoundationLayers<T>& f = track.layers;
  const T one(1.0);
  const LambdaPolynomial<T> Kp = Kelvin(f.s_pad, f.k_pad, v, w);
  const LambdaPolynomial<T> Kb = Kelvin(f.s_ballast, f.k_ballast, v, w);
  LambdaPolynomial<T> A = Add(Inertia(track.rho * track.A, v, w), Kp, one);
  A[4] += Complex<T>(track.E * track.I);
  const LambdaPolynomial<T> N =
      Add(Add(Inertia(f.m_sleeper, v, w), Kp, one), Kb, one);
  LayeredPolynomials<T> out;
  if (layers == 1) {
    out.characteristic = Add(Multiply(A, N), Multiply(Kp, Kp), -one);
    out.rail = N;
    out.sleeper = Kp;
  } else {
    const LambdaPolynomial<T> Kf = Kelvin(f.s_subgrade, f.k_subgrade, v, w);
    const LambdaPolynomial<T> Zb =
        Add(Add(Inertia(f.m_ballast, v, w), Kb, one), Kf, one);
    const LambdaPolynomial<T> M = Add(Multiply(N, Zb), Multiply(Kb, Kb), -one);
    out.characteristic =
        Add(Multiply(A, M), Multiply(Multiply(Kp, Kp), Zb), -one);
    out.rail = M;
    out.sleeper = Multiply(Kp, Zb);
  }
  out.degree = 4 + 2 * layers;
  return out;
}

/// Value and first derivative of `c` (degree <= 8) at `x` by Horner.
template <typename T>
void EvaluatePolynomial(const LambdaPolynomial<T>& c,
                        const Complex<T>& x,
                        Complex<T>* value,
                        Complex<T>* slope) {
  Complex<T> p = c[kMaxLayeredDegree];
  Complex<T> dp(T(0.0));
  for (int n = kMaxLayeredDegree - 1; n >= 0; --n) {
    dp = dp * x + p;
    p = p * x + c[n];
  }
  *value = p;
  *slope = dp;
}

}  // namespace railid

#endif  // RAILID_TRACK_LAYERED_POLYNOMIAL_H_
