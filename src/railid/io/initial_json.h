// SPDX-License-Identifier: MIT
// Initial-condition files for the free response (`identify free`):
//
//   {"format": "railid-initial/1",
//    "displacement": {"Z1": 0.001, "z03": 0.01, "psi3": 0.0},   // m, rad
//    "velocity":     {"z01": 0.05}}                              // m/s, rad/s
//
// Values are deviations from the static equilibrium in the vehicle
// coordinates q (names of VehicleDofName); absent keys are zero. Both
// objects are optional; unknown keys are rejected.
#ifndef RAILID_IO_INITIAL_JSON_H_
#define RAILID_IO_INITIAL_JSON_H_

#include <nlohmann/json.hpp>
#include <string>

#include "railid/data/initial_conditions.h"

namespace railid {

InitialConditions LoadInitialConditionsFile(const std::string& path);
InitialConditions InitialConditionsFromJson(const nlohmann::json& j,
                                            const std::string& file);

}  // namespace railid

#endif  // RAILID_IO_INITIAL_JSON_H_
