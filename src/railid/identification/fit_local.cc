// SPDX-License-Identifier: MIT
// The local stages of Fit: Ceres Levenberg-Marquardt (fit_stages.h).
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "railid/identification/fit_stages.h"

namespace railid::fit_internal {
namespace {

// How far (in box widths) Ceres may leave the box of a log-scaled parameter.
constexpr double kBoxMargin = 0.5;
// Iteration cap of the band-power stage.
constexpr int kCoarseIterations = 30;
// Initial trust-region radius of Levenberg-Marquardt (see StageSolver) of
// the first stage, and of a record stage that starts from the band-power
// optimum, already inside the record residual's basin, where Gauss-Newton
// steps are accurate and a strongly damped start only costs iterations.
constexpr double kInitialRadius = 1e-2;
constexpr double kPolishRadius = 1e2;
// Record-stage stop: near the optimum cost = m sigma^2 / 2 and an error of
// e standard errors adds e^2 sigma^2 / 2, so a relative change of 1e-10 is
// e = sqrt(1e-10 m), 2.5e-3 for m = 64 000 residuals; 1e-10 in u is ~1e-9
// relative in a log-scaled parameter. Both far below what the fit reports.
constexpr double kRecordFunctionTolerance = 1e-10;
constexpr double kParameterTolerance = 1e-10;
// Huber and Cauchy scales in units of the noise deviation (95 % efficiency).
constexpr double kHuberScale = 1.345;
constexpr double kCauchyScale = 2.385;

class RecordCost : public ceres::CostFunction {
 public:
  RecordCost(const RecordResidual* residual,
             ResidualKind kind,
             int* evaluations)
      : residual_(residual), kind_(kind), evaluations_(evaluations) {
    set_num_residuals(residual->num_residuals(kind));
    mutable_parameter_block_sizes()->push_back(residual->num_parameters());
  }
  bool Evaluate(double const* const* parameters,
                double* residuals,
                double** jacobians) const override {
    ++*evaluations_;
    return residual_->Evaluate(
        parameters[0], residuals, jacobians ? jacobians[0] : nullptr, kind_);
  }

 private:
  const RecordResidual* residual_;
  ResidualKind kind_;
  int* evaluations_;
};

class Progress : public ceres::IterationCallback {
 public:
  Progress(const FitOptions& options,
           const char* stage,
           std::vector<double>* history)
      : options_(options), stage_(stage), history_(history) {}
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& s) override {
    history_->push_back(s.cost);
    if (options_.progress) {
      char line[200];
      std::snprintf(line,
                    sizeof line,
                    "local %s stage: iter %3d  cost %.6e  |step| %.3e  "
                    "|gradient| %.3e",
                    stage_,
                    s.iteration,
                    s.cost,
                    s.step_norm,
                    s.gradient_max_norm);
      options_.progress(line);
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const FitOptions& options_;
  const char* stage_;  // "band-power", "record", "robust record"
  std::vector<double>* history_;
};

struct Stage {
  ResidualKind kind;
  FitLoss loss;
};

// The problem of one stage on `u`, the robust loss scaled by the noise
// deviation `sigma` of the previous record stage.
std::unique_ptr<ceres::Problem> StageProblem(
    const RecordResidual& residual,
    const std::vector<FreeParameter>& free,
    const Stage& stage,
    double sigma,
    std::vector<double>* u,
    int* evaluations) {
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  auto problem = std::make_unique<ceres::Problem>(problem_options);
  ceres::LossFunction* loss = nullptr;
  if (stage.loss == FitLoss::kHuber)
    loss = new ceres::HuberLoss(kHuberScale * sigma);
  if (stage.loss == FitLoss::kCauchy)
    loss = new ceres::CauchyLoss(kCauchyScale * sigma);
  problem->AddResidualBlock(
      new RecordCost(&residual, stage.kind, evaluations), loss, u->data());
  // Log-scaled parameters stay physical for any u, so Ceres may leave the
  // box by kBoxMargin of its width (a bound, not a wall at the truth);
  // linear ones (lower bound 0, e.g. kH) keep u >= 0: below, the
  // parameter would be negative.
  for (int m = 0; m < static_cast<int>(free.size()); ++m) {
    problem->SetParameterLowerBound(
        u->data(), m, free[m].log_scale ? -kBoxMargin : 0.0);
    problem->SetParameterUpperBound(u->data(), m, 1.0 + kBoxMargin);
  }
  // The band power hardly depends on the registration (no phases): it
  // stays where the registration search put it until the record stage.
  std::vector<int> registration;
  for (int m : {residual.speed_index(), residual.offset_index()})
    if (m >= 0) registration.push_back(m);
  if (stage.kind == ResidualKind::kBandPower && !registration.empty()) {
    if (static_cast<int>(registration.size()) == residual.num_parameters())
      return nullptr;
    problem->SetManifold(
        u->data(),
        new ceres::SubsetManifold(residual.num_parameters(), registration));
  }
  return problem;
}

ceres::Solver::Options StageSolver(const FitOptions& options,
                                   const Stage& stage,
                                   bool first) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  // The band-power stage only has to reach the record residual's basin.
  const bool coarse = stage.kind == ResidualKind::kBandPower;
  solver.max_num_iterations =
      coarse ? std::min(options.max_iterations, kCoarseIterations)
             : options.max_iterations;
  solver.function_tolerance = coarse ? 1e-8 : kRecordFunctionTolerance;
  solver.parameter_tolerance = kParameterTolerance;
  solver.gradient_tolerance = 1e-16;
  solver.logging_type = ceres::SILENT;
  // Start strongly damped (Ceres' LM parameter is 1 / radius on the
  // Jacobi-scaled problem) so that the first step cannot jump across the
  // box to a far, wrong basin; the radius grows as steps succeed.
  solver.initial_trust_region_radius = first ? kInitialRadius : kPolishRadius;
  return solver;
}

FitTermination Termination(const ceres::Solver::Summary& summary) {
  FitTermination out;
  out.message = summary.message;
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
      out.kind = TerminationKind::kConverged;
      break;
    case ceres::NO_CONVERGENCE:
      out.kind = TerminationKind::kNoConvergence;
      break;
    default:
      out.kind = TerminationKind::kFailure;
      break;
  }
  return out;
}

}  // namespace

std::unique_ptr<ceres::Problem> RunLocalStages(
    const RecordResidual& residual,
    const std::vector<FreeParameter>& free,
    const FitOptions& options,
    std::vector<double>* u,
    int* evaluations,
    LocalStage* local,
    double* sigma) {
  // First on the band-power residual (wide basin), then on the record
  // residual (maximum likelihood); with a robust loss, a plain record solve
  // first gives the noise scale of the loss.
  std::vector<Stage> stages = {{ResidualKind::kBandPower, FitLoss::kNone},
                               {ResidualKind::kRecord, FitLoss::kNone}};
  if (options.loss != FitLoss::kNone)
    stages.push_back({ResidualKind::kRecord, options.loss});
  // The transient's modal amplitudes are parameters too (projected out).
  const int dof =
      std::max(1,
               residual.num_residuals() - static_cast<int>(free.size()) -
                   residual.transient_parameters());
  std::unique_ptr<ceres::Problem> problem;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    problem.reset();  // one problem on u at a time
    problem = StageProblem(residual, free, stages[k], *sigma, u, evaluations);
    if (problem == nullptr) continue;  // nothing for this stage to move
    ceres::Solver::Options solver = StageSolver(options, stages[k], k == 0);
    const bool band_power = stages[k].kind == ResidualKind::kBandPower;
    const bool robust = stages[k].loss != FitLoss::kNone;
    local->stage_starts.emplace_back(
        static_cast<int>(local->cost_history.size()),
        band_power ? "band-power"
        : robust   ? "robust record"
                   : "record");
    Progress progress(options,
                      band_power ? "band-power (dimensionless)"
                      : robust   ? "robust record (N^2)"
                                 : "record (N^2)",
                      &local->cost_history);
    solver.callbacks.push_back(&progress);
    ceres::Solver::Summary summary;
    ceres::Solve(solver, problem.get(), &summary);
    local->iterations += static_cast<int>(summary.iterations.size()) - 1;
    if (stages[k].kind == ResidualKind::kBandPower) continue;
    *sigma = std::sqrt(2.0 * summary.final_cost / dof);
    local->termination = Termination(summary);
    local->cost = summary.final_cost;
  }
  local->loss = options.loss;
  return problem;
}

}  // namespace railid::fit_internal
