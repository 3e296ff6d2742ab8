// SPDX-License-Identifier: MIT
#include "railid/design/report.h"

#include <cstdarg>
#include <cstdio>
#include <vector>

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

std::string CandidateReport(const char* label,
                            const Study& study,
                            const CandidateEvaluation& e) {
  std::string out;
  AppendFormat(&out,
               "  %s: objective %.6g%s%s\n",
               label,
               e.objective,
               e.feasible ? ", feasible" : ", NOT feasible",
               e.ok ? "" : (" (" + e.message + ")").c_str());
  for (std::size_t c = 0; c < study.constraints.size(); ++c) {
    AppendFormat(&out,
                 "    %-28s %.6g (violation %.3g)\n",
                 e.constraints[c].name.c_str(),
                 e.constraints[c].value,
                 e.violation[c]);
  }
  return out;
}

}  // namespace railid
