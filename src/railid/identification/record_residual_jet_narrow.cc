// SPDX-License-Identifier: MIT
// RecordResidual::ModelComponents<N> for N = 0 (values only) to 4 free parameters
// (record_residual_jet.h).
#include "railid/identification/record_residual_jet.h"

namespace railid {

template bool RecordResidual::ModelComponents<0>(
    const double*, std::vector<double>*, std::vector<double>*) const;
template bool RecordResidual::ModelComponents<1>(
    const double*, std::vector<double>*, std::vector<double>*) const;
template bool RecordResidual::ModelComponents<2>(
    const double*, std::vector<double>*, std::vector<double>*) const;
template bool RecordResidual::ModelComponents<3>(
    const double*, std::vector<double>*, std::vector<double>*) const;
template bool RecordResidual::ModelComponents<4>(
    const double*, std::vector<double>*, std::vector<double>*) const;

}  // namespace railid
