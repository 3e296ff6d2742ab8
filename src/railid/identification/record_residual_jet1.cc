// SPDX-License-Identifier: MIT
// RecordResidual::ModelComponents<1> (record_residual_jet.h).
#include "railid/identification/record_residual_jet.h"

namespace railid {

template bool RecordResidual::ModelComponents<1>(
    const double*, std::vector<double>*, std::vector<double>*) const;

}  // namespace railid
