// SPDX-License-Identifier: MIT
// Adaptive Gauss-Kronrod G7/K15 quadrature of vector-valued integrands, the
// independent reference for the Fourier integrals of the track tests.
#ifndef RAILID_TESTING_GAUSS_KRONROD_H_
#define RAILID_TESTING_GAUSS_KRONROD_H_

#include <algorithm>
#include <array>
#include <complex>
#include <functional>
#include <vector>

namespace railid {
namespace testing {

// Gauss-Kronrod G7/K15 (QUADPACK qk15 nodes and weights).
inline constexpr std::array<double, 8> kKronrodNodes = {
    0.991455371120812639206854697526329,
    0.949107912342758524526189684047851,
    0.864864423359769072789712788640926,
    0.741531185599394439863864773280788,
    0.586087235467691130294144845693013,
    0.405845151377397166906606412076961,
    0.207784955007898467600689403773245,
    0.0};
inline constexpr std::array<double, 8> kKronrodWeights = {
    0.022935322010529224963732008058970,
    0.063092092629978553290700663189204,
    0.104790010322250183839876322541518,
    0.140653259715525918745189590510238,
    0.169004726639267902826583426598550,
    0.190350578064785409913256402421014,
    0.204432940075298892414161999234649,
    0.209482141084727828012999174891714};
// Gauss weights of the nodes kKronrodNodes[1], [3], [5], [7].
inline constexpr std::array<double, 4> kGaussWeights = {
    0.129484966168869693270611432679082,
    0.279705391489276667901467771423780,
    0.381830050505118944950369775488975,
    0.417959183673469387755102040816327};

using VectorIntegrand =
    std::function<void(double, std::vector<std::complex<double>>*)>;

/// Adds the integral of f over [a, b] to *sum; bisects while the G7/K15
/// difference of any component exceeds tol (b - a).
inline void Integrate(const VectorIntegrand& f,
                      double a,
                      double b,
                      double tol,
                      int depth,
                      std::vector<std::complex<double>>* sum) {
  const size_t n = sum->size();
  std::vector<std::complex<double>> kronrod(n, std::complex<double>(0.0)),
      gauss(n, std::complex<double>(0.0)), value(n);
  const double center = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  for (int j = 0; j < 8; ++j) {
    for (int sign : {-1, 1}) {
      if (j == 7 && sign == 1) continue;  // the centre once
      f(center + sign * half * kKronrodNodes[j], &value);
      for (size_t m = 0; m < n; ++m) {
        kronrod[m] += kKronrodWeights[j] * value[m];
        if (j % 2 == 1) gauss[m] += kGaussWeights[j / 2] * value[m];
      }
    }
  }
  double error = 0.0;
  for (size_t m = 0; m < n; ++m) {
    error = std::max(error, half * std::abs(kronrod[m] - gauss[m]));
  }
  if (error > tol * (b - a) && depth < 40) {
    Integrate(f, a, center, tol, depth + 1, sum);
    Integrate(f, center, b, tol, depth + 1, sum);
    return;
  }
  for (size_t m = 0; m < n; ++m) (*sum)[m] += half * kronrod[m];
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTING_GAUSS_KRONROD_H_
