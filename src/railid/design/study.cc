// SPDX-License-Identifier: MIT
#include "railid/design/study.h"

#include "railid/core/check.h"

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
  switch (spec.kind) {
    case QuantityKind::kMinDampingRatio:
      return "min_damping_ratio";
    case QuantityKind::kCriticalSpeed:
      return "critical_speed";
    case QuantityKind::kWheelForceRms:
      return "wheel_force_rms";
    case QuantityKind::kWheelForceMaxRms:
      return "wheel_force_max_rms";
    case QuantityKind::kCarbodyAccelerationRms:
      return "carbody_acceleration_rms";
    case QuantityKind::kModalFrequency:
      return spec.mode_name + "_hz";
    case QuantityKind::kStaticSuspensionDeflection:
      return "static_suspension_deflection";
  }
  return "";
}

}  // namespace railid
