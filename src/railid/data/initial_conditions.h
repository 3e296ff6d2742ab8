// SPDX-License-Identifier: MIT
// The initial state of a free response (identify free); the file form is
// io/initial_json.h.
#ifndef RAILID_DATA_INITIAL_CONDITIONS_H_
#define RAILID_DATA_INITIAL_CONDITIONS_H_

#include "railid/vehicle/direct_vehicle.h"

namespace railid {

/// Initial state relative to the static equilibrium (paper eqs. 10, 17).
struct InitialConditions {
  VehicleVector<double> displacement =
      VehicleVector<double>::Zero();  ///< [m, rad]
  VehicleVector<double> velocity =
      VehicleVector<double>::Zero();  ///< [m/s, rad/s]
};

}  // namespace railid

#endif  // RAILID_DATA_INITIAL_CONDITIONS_H_
