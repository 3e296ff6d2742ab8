// SPDX-License-Identifier: MIT
// RecordResidual::ModelComponents<N> for N = 5 to 8 free parameters
// (record_residual_jet.h).
#include "railid/identification/record_residual_jet.h"

namespace railid {

template bool RecordResidual::ModelComponents<5>(
    const double*, std::vector<double>*, std::vector<double>*) const;
template bool RecordResidual::ModelComponents<6>(
    const double*, std::vector<double>*, std::vector<double>*) const;
template bool RecordResidual::ModelComponents<7>(
    const double*, std::vector<double>*, std::vector<double>*) const;
template bool RecordResidual::ModelComponents<8>(
    const double*, std::vector<double>*, std::vector<double>*) const;

}  // namespace railid
