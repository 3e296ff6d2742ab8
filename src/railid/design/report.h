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

/// "  <label>: objective ..., feasible" and one line per constraint with its
/// value and violation.
std::string CandidateReport(const char* label,
                            const Study& study,
                            const CandidateEvaluation& e);

}  // namespace railid

#endif  // RAILID_DESIGN_REPORT_H_
