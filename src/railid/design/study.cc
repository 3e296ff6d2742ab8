// SPDX-License-Identifier: MIT
#include "railid/design/study.h"

#include "railid/core/check.h"
#include "railid/design/quantity_table.h"

namespace railid {

Parameters<double> ApplyVariables(const Study& study,
                                  const std::vector<double>& x) {
  RAILID_CHECK(x.size() == study.variables.size(), "one value per variable");
  Parameters<double> p = study.params;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int index : study.variables[i].parameters)
      ParameterByIndex(p, index) = x[i];
  }
  return p;
}

std::vector<double> StartingPoint(const Study& study) {
  std::vector<double> x;
  for (const DesignVariable& v : study.variables) x.push_back(v.start);
  return x;
}

std::string QuantityName(const QuantitySpec& spec) {
  // Modal frequencies are named after their mode, whichever it is.
  if (spec.kind == QuantityKind::kModalFrequency) return spec.mode_name + "_hz";
  return QuantityInfoOf(spec).name;
}

}  // namespace railid
