// SPDX-License-Identifier: MIT
// The human text of the design summaries (TuneSummary::BriefReport,
// SweepSummary::BriefReport): printf-style lines, the same bytes the
// commands printed when they formatted them themselves.
#ifndef RAILID_DESIGN_REPORT_H_
#define RAILID_DESIGN_REPORT_H_

#include <string>

#include "railid/design/candidate.h"
#include "railid/design/study.h"

namespace railid {

/// Appends printf(format, ...) to *out.
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void AppendFormat(std::string* out, const char* format, ...);

/// How far `value` is inside the constraint's bounds, in the quantity's
/// unit (the smaller of value - min and max - value; < 0: violated).
double ConstraintMargin(const DesignConstraint& c, double value);

/// "  <label>: objective ..., feasible", one line per objective term (value
/// with its unit, weight, contribution) and one per constraint (value,
/// margin with its unit, the relative violation explained).
std::string CandidateReport(const char* label,
                            const Study& study,
                            const CandidateEvaluation& e);

}  // namespace railid

#endif  // RAILID_DESIGN_REPORT_H_
