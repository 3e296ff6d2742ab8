// SPDX-License-Identifier: MIT
// Test functions for the zero finder built from closed forms.
#ifndef RAILID_TESTING_ANALYTIC_FUNCTIONS_H_
#define RAILID_TESTING_ANALYTIC_FUNCTIONS_H_

#include <complex>
#include <functional>
#include <utility>
#include <vector>

#include "railid/numerics/analytic_function.h"

namespace railid {
namespace testing {

/// D from its value and derivative (log via std::log; fine for the moderate
/// magnitudes of the test functions).
inline AnalyticFunction FromValue(
    std::function<std::complex<double>(std::complex<double>)> f,
    std::function<std::complex<double>(std::complex<double>)> df) {
  return [f, df](std::complex<double> z) {
    const std::complex<double> value = f(z);
    AnalyticSample s;
    s.log_value = std::log(value);
    s.log_derivative = df(z) / value;
    s.ok = true;
    return s;
  };
}

/// D = prod_j (z - r_j)^{m_j}, log D and D'/D as sums (no overflow).
inline AnalyticFunction FromRoots(
    std::vector<std::pair<std::complex<double>, int>> roots) {
  return [roots](std::complex<double> z) {
    AnalyticSample s;
    for (const auto& [r, m] : roots) {
      s.log_value += double(m) * std::log(z - r);
      s.log_derivative += double(m) / (z - r);
    }
    s.ok = true;
    return s;
  };
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTING_ANALYTIC_FUNCTIONS_H_
