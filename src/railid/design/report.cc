// SPDX-License-Identifier: MIT
#include "railid/design/report.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <vector>

#include "railid/design/quantity_table.h"

namespace railid {

void AppendFormat(std::string* out, const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  if (n > 0) {
    std::vector<char> buffer(static_cast<std::size_t>(n) + 1);
    std::vsnprintf(buffer.data(), buffer.size(), format, args);
    out->append(buffer.data(), static_cast<std::size_t>(n));
  }
  va_end(args);
}

namespace {

// "min_damping_ratio >= 0.05 -", "0.7 Hz <= carbody_bounce_hz <= 1.4 Hz".
std::string ConstraintText(const DesignConstraint& c, const char* unit) {
  std::string out;
  const std::string name = QuantityName(c.quantity);
  if (c.min && c.max) {
    AppendFormat(
        &out, "%.6g <= %s <= %.6g %s", *c.min, name.c_str(), *c.max, unit);
  } else if (c.min) {
    AppendFormat(&out, "%s >= %.6g %s", name.c_str(), *c.min, unit);
  } else if (c.max) {
    AppendFormat(&out, "%s <= %.6g %s", name.c_str(), *c.max, unit);
  } else {
    out = name;
  }
  return out;
}

}  // namespace

double ConstraintMargin(const DesignConstraint& c, double value) {
  double margin = std::numeric_limits<double>::infinity();
  if (c.min) margin = std::min(margin, value - *c.min);
  if (c.max) margin = std::min(margin, *c.max - value);
  return margin;
}

std::string CandidateReport(const char* label,
                            const Study& study,
                            const CandidateEvaluation& e) {
  std::string out;
  AppendFormat(&out,
               "  %s: objective %.6g (%s)%s%s\n",
               label,
               e.objective,
               study.objective.maximize ? "maximised" : "minimised",
               e.feasible ? ", feasible" : ", NOT feasible",
               e.ok ? "" : (" (" + e.message + ")").c_str());
  for (std::size_t t = 0;
       t < e.terms.size() && t < study.objective.terms.size();
       ++t) {
    const ObjectiveTerm& term = study.objective.terms[t];
    const char* unit = QuantityInfoOf(term.quantity).unit;
    AppendFormat(&out,
                 "    term %-30s %.6g %s x weight %.6g = %.6g\n",
                 e.terms[t].name.c_str(),
                 e.terms[t].value,
                 unit,
                 term.weight,
                 term.weight * e.terms[t].value);
  }
  for (std::size_t c = 0; c < study.constraints.size(); ++c) {
    const DesignConstraint& spec = study.constraints[c];
    const char* unit = QuantityInfoOf(spec.quantity).unit;
    const double value = e.constraints[c].value;
    const double margin = ConstraintMargin(spec, value);
    // violation: the largest (bound - q) / |bound| over the speeds; its
    // negative is the margin as a fraction of the bound.
    AppendFormat(&out,
                 "    constraint %s: %.6g %s, margin %+.4g %s, %s (relative "
                 "violation %.3g = -margin / |bound|; <= 0 is satisfied)\n",
                 ConstraintText(spec, unit).c_str(),
                 value,
                 unit,
                 margin,
                 unit,
                 !(e.violation[c] <= 0.0) ? "VIOLATED"
                 : e.violation[c] > -1e-3 ? "active: at its bound"
                                          : "satisfied",
                 e.violation[c]);
  }
  return out;
}

}  // namespace railid
