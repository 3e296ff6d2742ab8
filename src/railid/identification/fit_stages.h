// SPDX-License-Identifier: MIT
// The stages of Fit (fit.cc), one function each, in the order Fit runs
// them: the NLopt global search (fit_global.cc), the Ceres stages
// (fit_local.cc), then the covariance, identifiability and intervals
// (fit_uncertainty.cc). Internal to identification/.
#ifndef RAILID_IDENTIFICATION_FIT_STAGES_H_
#define RAILID_IDENTIFICATION_FIT_STAGES_H_

#include <memory>
#include <vector>

#include "railid/identification/fit.h"

namespace ceres {
class Problem;
}  // namespace ceres

namespace railid::fit_internal {

/// The registration search over the bounds of the free v and
/// dx_irregularity from `u` (RecordResidual::speed_index, offset_index);
/// their entries of `u` become its best point.
void RunRegistrationSearch(const RecordResidual& residual,
                           const FitOptions& options,
                           std::vector<double>* u,
                           RegistrationStage* stage);

/// The misregistration test at the estimate `u` with noise level `sigma`
/// over the default ranges (kSpeedRange, kProfileOffsetRange) around it.
RegistrationSearch CheckRegistration(const RecordResidual& residual,
                                     const std::vector<double>& u,
                                     double sigma);

/// NLopt on the band-power residual over the box [0, 1]^n from `u`; `u`
/// becomes the best point seen (budget and round-off stops keep it). The
/// free v and dx_irregularity stay where the registration search put them
/// (the band power hardly depends on them).
void RunGlobalSearch(const RecordResidual& residual,
                     const std::vector<FreeParameter>& free,
                     const FitOptions& options,
                     std::vector<double>* u,
                     GlobalStage* global);

/// Ceres Levenberg-Marquardt from `u`: the band-power stage, the record
/// stage and, with a robust loss, a robust record stage; `u` becomes the
/// optimum. Returns the last stage's problem (the covariance is computed on
/// it) and in `sigma` the noise estimate of the last record stage [N].
/// `evaluations` counts residual evaluations, also those of the returned
/// problem later on.
std::unique_ptr<ceres::Problem> RunLocalStages(
    const RecordResidual& residual,
    const std::vector<FreeParameter>& free,
    const FitOptions& options,
    std::vector<double>* u,
    int* evaluations,
    LocalStage* local,
    double* sigma);

/// Covariance of the optimum `u` of `problem` scaled by sigma^2, the rank
/// analysis of J^T J, standard errors, 95 % intervals, identifiability and
/// correlations. `estimate` are the paper values at `u`.
Uncertainty EstimateUncertainty(ceres::Problem* problem,
                                const RecordResidual& residual,
                                const std::vector<FreeParameter>& free,
                                std::vector<double>& u,
                                double sigma,
                                double identifiable_relative_error,
                                const std::vector<double>& estimate);

}  // namespace railid::fit_internal

#endif  // RAILID_IDENTIFICATION_FIT_STAGES_H_
