// SPDX-License-Identifier: MIT
// Moving-frame Green's function of the layered track (issue 17): rail on pad
// on a smeared sleeper mass on ballast (two layers), optionally on a ballast
// mass and subgrade (three layers), all per metre of track, both rails:
//
//   B(xi, w)   = sum_j sigma_j e^{lambda_j xi} N(lambda_j) / P'(lambda_j)
//                H(sigma_j xi),                 sigma_j = -sgn Re lambda_j,
//   B_s(xi, w) = the same with the sleeper numerator
//   (track/layered_polynomial.h)
//
// with lambda_j the 4 + 2n roots of the characteristic polynomial P. Roots:
// Aberth-Ehrlich iteration in double from the v -> 0 asymptotics, or from the
// balanced companion matrix's eigenvalues when that fails, then one Newton
// step in T (exact first derivatives for ceres::Jet). Exponentials are formed
// only for the selected half-line, so the 2n "sleeper wake" roots
// lambda ~ (w - p_N)/v, which grow like 1/v, never overflow.
//
// Count: for Re w right of LayeredSignSelection().abscissa, 2 roots have
// Re lambda < 0 (they build B ahead of the load) and 2 + 2n have Re > 0
// (behind: the rail's two plus the mass layers' wake). At v = 0 exactly the
// degree drops to 4 (2 + 2); the wake's residues vanish like v^7, so the limit
// is continuous. docs/green-function.md, "Layered track".
#ifndef RAILID_TRACK_LAYERED_GREEN_FUNCTION_H_
#define RAILID_TRACK_LAYERED_GREEN_FUNCTION_H_

#include <array>
#include <complex>

#include "railid/core/complex.h"
#include "railid/params/parameters.h"
#include "railid/track/layered_polynomial.h"

namespace railid {

/// Labelled roots of the layered characteristic polynomial. [1/m]
template <typename T>
struct LayeredRoots {
  /// lambda[0 .. num_ahead) have Re < 0 (xi > 0), the rest up to `degree`
  /// have Re > 0 (xi < 0).
  std::array<Complex<T>, kMaxLayeredDegree> lambda;
  int num_ahead = 0;
  int degree = 0;  ///< number of roots used: 4 + 2n, or 4 at v = 0
  /// P and the numerators at (v, w), for the residues.
  LayeredPolynomials<T> polynomials;
  /// N(lambda_j) / P'(lambda_j) for the rail and the sleeper numerator, from
  /// layered_internal::ComputeResidues (P' as the product over the roots).
  std::array<Complex<T>, kMaxLayeredDegree> rail_residue;
  std::array<Complex<T>, kMaxLayeredDegree> sleeper_residue;
  /// False unless the split is 2 + (degree - 2) with no root on (numerically
  /// at) Re lambda = 0 and the roots converged: w left of the sign-selection
  /// abscissa or on the undamped continuous spectrum. Do not evaluate then.
  bool valid = false;
};

/// Roots for a layered `track` at v >= 0 [m/s] and w [1/s] (e^{wt}).
template <typename T>
LayeredRoots<T> SolveLayeredRoots(const TrackParameters<T>& track,
                                  const T& v,
                                  const Complex<T>& w);

/// Which deflection a Green's function gives.
enum class LayeredOutput {
  kRail,    ///< the rail, B [m/N]
  kSleeper  ///< the sleeper layer under a rail load, B_s [m/N]
};

/// d^n B / d xi^n (n = 0..4) at xi [m] from valid roots; at xi = 0 the
/// one-sided value from xi -> 0+. Close roots of the selected set are summed
/// as a divided difference (removable collision). [m/N / m^n]
template <typename T>
Complex<T> LayeredGreenDerivative(const LayeredRoots<T>& roots,
                                  const T& xi,
                                  int n,
                                  LayeredOutput output = LayeredOutput::kRail);

/// G_ij = B(L_i - L_j, w), rail deflection at wheel i per unit load at j.
template <typename T>
std::array<std::array<Complex<T>, 4>, 4> LayeredReceptanceMatrix(
    const LayeredRoots<T>& roots, const std::array<T, 4>& L);

/// The abscissa right of which sign selection is the analytic continuation
/// for a layered track: lambda = i kappa is a root iff w = p + i v kappa with
/// p a fixed-frame temporal root, D(p, kappa) = 0 (P with lambda = i kappa,
/// v = 0). So abscissa = max over real kappa and all branches of Re p; it
/// does not depend on v. kappa and p are where the maximum is attained.
struct LayeredSelection {
  double abscissa = 0.0;   ///< [1/s]
  double kappa = 0.0;      ///< wavenumber of the least-damped wave [1/m]
  std::complex<double> p;  ///< its temporal root, Re p = abscissa [1/s]
};
LayeredSelection LayeredSignSelection(const TrackParameters<double>& track);

/// Convenience: B(xi, w) in double; RAILID_CHECKs that the roots are valid.
std::complex<double> LayeredGreenAt(const TrackParameters<double>& track,
                                    double v,
                                    std::complex<double> w,
                                    double xi);

namespace layered_internal {

/// Roots in double of P (coefficients c, nominal degree `degree`, 4 when
/// the coefficients above lambda^4 are zero), from the v -> 0 asymptotic
/// starts for `track` (rail_at_zero: the rail numerator at lambda = 0, i.e.
/// M(w)) or from the companion matrix. Returns the number of roots (the
/// effective degree) in *count and the worst backward error.
double SolveLayeredDouble(
    const TrackParameters<double>& track,
    double v,
    std::complex<double> w,
    const LambdaPolynomial<double>& c,
    std::complex<double> rail_at_zero,
    int degree,
    std::array<std::complex<double>, kMaxLayeredDegree>* roots,
    int* count);

}  // namespace layered_internal

}  // namespace railid

#include "railid/track/layered_green_function_impl.h"

#endif  // RAILID_TRACK_LAYERED_GREEN_FUNCTION_H_
