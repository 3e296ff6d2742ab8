// SPDX-License-Identifier: MIT
// RecordResidual::ModelComponents<5> (record_residual_jet.h).
#include "railid/identification/record_residual_jet.h"

namespace railid {

template bool RecordResidual::ModelComponents<5>(
    const double*, std::vector<double>*, std::vector<double>*) const;

}  // namespace railid
