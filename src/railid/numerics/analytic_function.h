// SPDX-License-Identifier: MIT
// The interface between characteristic functions and the certified zero
// finder: a function of complex w evaluated on railid's proper sheet.
#ifndef RAILID_NUMERICS_ANALYTIC_FUNCTION_H_
#define RAILID_NUMERICS_ANALYTIC_FUNCTION_H_

#include <complex>
#include <functional>

namespace railid {

/// One evaluation of D at w.
struct AnalyticSample {
  /// log D = log|D| + i arg D (arg in (-pi, pi]); the zero finder only uses
  /// differences of the phase and |D| ratios, so D may be scaled by any
  /// constant and may be huge or tiny without overflow.
  std::complex<double> log_value;
  /// D'(w) / D(w) (Jacobi: tr(A^-1 A')).
  std::complex<double> log_derivative;
  /// False where D is not defined (a pinch point, a singular evaluation).
  bool ok = false;
};

/// A pure function of w (no state between calls, so boxes can be evaluated
/// in any order and in parallel).
using AnalyticFunction = std::function<AnalyticSample(std::complex<double>)>;

}  // namespace railid

#endif  // RAILID_NUMERICS_ANALYTIC_FUNCTION_H_
