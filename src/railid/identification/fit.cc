// SPDX-License-Identifier: MIT
#include "railid/identification/fit.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlopt.hpp>

#include "railid/core/check.h"
#include "railid/core/error.h"

namespace railid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Eigenvalues of the normalised J^T J below this fraction of the largest
// mark directions the record does not inform.
constexpr double kRankTolerance = 1e-10;
// Components of such a direction above this magnitude name its parameters.
constexpr double kNullDirectionShare = 0.3;
// How far (in box widths) Ceres may leave the box of a log-scaled parameter.
constexpr double kBoxMargin = 0.5;
// Iteration cap of the band-power stage.
constexpr int kCoarseIterations = 30;
// Initial trust-region radius of Levenberg-Marquardt (see Fit) of the first
// stage, and of a record stage that starts from the band-power optimum,
// already inside the record residual's basin, where Gauss-Newton steps are
// accurate and a strongly damped start only costs iterations.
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
  Progress(const FitOptions& options, std::vector<double>* history)
      : options_(options), history_(history) {}
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& s) override {
    history_->push_back(s.cost);
    if (options_.progress) {
      char line[160];
      std::snprintf(line,
                    sizeof line,
                    "local  iter %3d  cost %.6e  |step| %.3e  |gradient| %.3e",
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
  std::vector<double>* history_;
};

struct GlobalData {
  const RecordResidual* residual;
  std::vector<double> e;
  std::vector<double> best;
  double best_cost = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  const FitOptions* options;
};

double GlobalObjective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto* g = static_cast<GlobalData*>(data);
  ++g->evaluations;
  double cost = 1e300;
  if (g->residual->Evaluate(
          x, g->e.data(), nullptr, ResidualKind::kBandPower)) {
    cost = 0.0;
    for (double r : g->e) cost += 0.5 * r * r;
  }
  if (cost < g->best_cost) {
    g->best_cost = cost;
    g->best.assign(x, x + n);
    if (g->options->progress) {
      char line[120];
      std::snprintf(line,
                    sizeof line,
                    "global eval %4d  best cost %.6e",
                    g->evaluations,
                    cost);
      g->options->progress(line);
    }
  }
  return cost;
}

nlopt::algorithm NloptAlgorithm(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::kDirectL:
      return nlopt::GN_DIRECT_L;
    case GlobalAlgorithm::kCrs2Lm:
      return nlopt::GN_CRS2_LM;
    case GlobalAlgorithm::kMlslLds:
      return nlopt::G_MLSL_LDS;
    case GlobalAlgorithm::kIsres:
      return nlopt::GN_ISRES;
  }
  return nlopt::GN_DIRECT_L;
}

double Rms(const std::vector<double>& x, double mean) {
  double s = 0.0;
  for (double v : x) s += (v - mean) * (v - mean);
  return std::sqrt(s / static_cast<double>(x.size()));
}

}  // namespace

const char* ToString(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::kDirectL:
      return "direct_l";
    case GlobalAlgorithm::kCrs2Lm:
      return "crs2_lm";
    case GlobalAlgorithm::kMlslLds:
      return "mlsl_lds";
    case GlobalAlgorithm::kIsres:
      return "isres";
  }
  return "?";
}

const char* ToString(FitLoss loss) {
  switch (loss) {
    case FitLoss::kNone:
      return "none";
    case FitLoss::kHuber:
      return "huber";
    case FitLoss::kCauchy:
      return "cauchy";
  }
  return "?";
}

namespace {

// The free set, its bounds and the residual band: options, then the
// dataset's fit block, then the built-in defaults. Everything here is checked
// before any model evaluation, so bad input costs nothing.
struct FitSetup {
  std::vector<FreeParameter> free;
  std::vector<std::pair<std::string, std::array<double, 2>>> bounds;
  ResidualOptions residual;
};

FitSetup ResolveFitSetup(const Dataset& dataset, const FitOptions& options) {
  FitSetup setup;
  std::vector<std::string> names = options.free;
  std::string where = "--free";
  std::string file;
  if (names.empty() && dataset.fit) {
    names = dataset.fit->free;
    where = "/fit/free";
    file = dataset.file;
  }
  if (names.empty()) names = {"s", "k", "sH", "kH"};
  // The option bounds on their own first, so that a bad one is reported
  // where it was given rather than at the free list.
  for (const auto& b : options.bounds) {
    MakeFreeParameters({b.first}, {b}, dataset.params, "", "--bounds");
  }
  if (dataset.fit) setup.bounds = dataset.fit->bounds;
  for (const auto& b : options.bounds) setup.bounds.push_back(b);
  setup.free =
      MakeFreeParameters(names, setup.bounds, dataset.params, file, where);

  setup.residual = options.residual;
  std::string band_file;
  std::string band_where = "--band";
  bool user_band = true;
  if (options.band_hz) {
    setup.residual.band_hz = *options.band_hz;
  } else if (dataset.fit && dataset.fit->band_hz) {
    setup.residual.band_hz = *dataset.fit->band_hz;
    band_file = dataset.file;
    band_where = "/fit/band_hz";
  } else {
    user_band = false;
  }
  const std::array<double, 2>& band = setup.residual.band_hz;
  if (!(band[0] >= 0.0 && band[0] < band[1])) {
    throw InputError(band_file, band_where, "expected 0 <= f_lo < f_hi Hz");
  }
  // A band given by the user must lie below the record's Nyquist frequency
  // (the built-in default is clipped to the record instead).
  const double nyquist = dataset.record.sample_rate / 2.0;
  if (user_band && band[1] > nyquist) {
    char text[200];
    std::snprintf(text,
                  sizeof text,
                  "the band %g - %g Hz reaches above the record's Nyquist "
                  "frequency %g Hz (sample rate %g Hz): expected f_hi <= %g Hz",
                  band[0],
                  band[1],
                  nyquist,
                  dataset.record.sample_rate,
                  nyquist);
    throw InputError(band_file, band_where, text);
  }
  return setup;
}

}  // namespace

std::vector<FreeParameter> CheckFitInputs(const Dataset& dataset,
                                          const FitOptions& options) {
  return ResolveFitSetup(dataset, options).free;
}

FitSummary Fit(const Dataset& dataset, const FitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FitSummary out;
  FitSetup setup = ResolveFitSetup(dataset, options);
  out.seed = options.seed;
  out.free = std::move(setup.free);
  const std::vector<std::pair<std::string, std::array<double, 2>>>& bounds =
      setup.bounds;
  const ResidualOptions& residual_options = setup.residual;
  const int n = static_cast<int>(out.free.size());

  const RecordResidual residual(dataset, out.free, residual_options);
  out.band_hz = residual.band_hz();
  out.notes = residual.notes();
  for (const std::string& note : out.notes)
    if (options.progress) options.progress("note: " + note);
  out.lead_in = residual.lead_in();
  out.num_residuals = residual.num_residuals();

  Parameters<double> initial = dataset.params;
  std::vector<double> u(n);
  for (int m = 0; m < n; ++m) {
    out.initial.push_back(ParameterByIndex(initial, out.free[m].index));
    u[m] = out.free[m].Normalised(out.initial[m]);
  }

  bool all_bounded = dataset.fit.has_value();
  for (const FreeParameter& f : out.free) {
    bool given = false;
    for (const auto& b : bounds) given = given || b.first == f.name;
    all_bounded = all_bounded && given;
  }
  out.method = options.method.value_or(all_bounded ? FitMethod::kGlobal
                                                   : FitMethod::kLocal);
  int evaluations = 0;
  if (out.method == FitMethod::kGlobal) {
    GlobalData data;
    data.residual = &residual;
    data.e.resize(residual.num_residuals(ResidualKind::kBandPower));
    data.options = &options;
    data.best = u;
    nlopt::opt opt(NloptAlgorithm(options.algorithm), n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(GlobalObjective, &data);
    opt.set_maxeval(options.global_evaluations);
    nlopt::opt local(nlopt::LN_BOBYQA, n);
    local.set_xtol_rel(1e-4);
    if (options.algorithm == GlobalAlgorithm::kMlslLds)
      opt.set_local_optimizer(local);
    nlopt::srand(options.seed);
    std::vector<double> x = u;
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // Budget or round-off stops keep the best point seen (data.best).
    }
    u = data.best;
    out.global_algorithm = ToString(options.algorithm);
    out.global_evaluations = data.evaluations;
    out.global_cost = data.best_cost;
    for (int m = 0; m < n; ++m)
      out.global_best.push_back(out.free[m].Value(u[m]));
    evaluations += data.evaluations;
  }

  // Ceres Levenberg-Marquardt: first on the band-power residual (wide
  // basin), then on the record residual (maximum likelihood); with a robust
  // loss, a plain record solve first gives the noise scale of the loss.
  struct Stage {
    ResidualKind kind;
    FitLoss loss;
  };
  std::vector<Stage> stages = {{ResidualKind::kBandPower, FitLoss::kNone},
                               {ResidualKind::kRecord, FitLoss::kNone}};
  if (options.loss != FitLoss::kNone)
    stages.push_back({ResidualKind::kRecord, options.loss});
  ceres::Solver::Summary summary;
  double sigma = 0.0;
  for (std::size_t stage_index = 0; stage_index < stages.size();
       ++stage_index) {
    const FitLoss stage = stages[stage_index].loss;
    const ResidualKind kind = stages[stage_index].kind;
    const bool last = stage_index + 1 == stages.size();
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    ceres::LossFunction* loss = nullptr;
    if (stage == FitLoss::kHuber)
      loss = new ceres::HuberLoss(kHuberScale * sigma);
    if (stage == FitLoss::kCauchy)
      loss = new ceres::CauchyLoss(kCauchyScale * sigma);
    problem.AddResidualBlock(
        new RecordCost(&residual, kind, &evaluations), loss, u.data());
    // Log-scaled parameters stay physical for any u, so Ceres may leave the
    // box by kBoxMargin of its width (a bound, not a wall at the truth);
    // linear ones (lower bound 0, e.g. kH) keep u >= 0: below, the
    // parameter would be negative.
    for (int m = 0; m < n; ++m) {
      problem.SetParameterLowerBound(
          u.data(), m, out.free[m].log_scale ? -kBoxMargin : 0.0);
      problem.SetParameterUpperBound(u.data(), m, 1.0 + kBoxMargin);
    }
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    // The band-power stage only has to reach the record residual's basin.
    const bool coarse = kind == ResidualKind::kBandPower;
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
    solver.initial_trust_region_radius =
        stage_index == 0 ? kInitialRadius : kPolishRadius;
    Progress progress(options, &out.cost_history);
    solver.callbacks.push_back(&progress);
    ceres::Solve(solver, &problem, &summary);
    out.iterations += static_cast<int>(summary.iterations.size()) - 1;
    const int dof = std::max(1, residual.num_residuals() - n);
    if (kind == ResidualKind::kRecord)
      sigma = std::sqrt(2.0 * summary.final_cost / dof);
    if (kind == ResidualKind::kBandPower) continue;
    if (last) {
      out.termination = std::string(ceres::TerminationTypeToString(
                            summary.termination_type)) +
                        ": " + summary.message;
      out.cost = summary.final_cost;
      // Covariance of u (unit-variance residuals), scaled by sigma^2.
      ceres::Covariance::Options covariance_options;
      covariance_options.algorithm_type = ceres::DENSE_SVD;
      covariance_options.null_space_rank = -1;
      covariance_options.min_reciprocal_condition_number = 1e-14;
      ceres::Covariance covariance(covariance_options);
      std::vector<double> C(n * n, kNaN);
      const std::vector<std::pair<const double*, const double*>> blocks = {
          {u.data(), u.data()}};
      out.covariance_ok =
          covariance.Compute(blocks, &problem) &&
          covariance.GetCovarianceBlock(u.data(), u.data(), C.data());
      // Own rank analysis of J^T J with unit-normalised columns, to name the
      // parameters the record cannot inform.
      std::vector<double> e(residual.num_residuals());
      std::vector<double> J(residual.num_residuals() * n);
      out.identifiable.assign(n, true);
      out.identifiability_notes.assign(n, "");
      if (residual.Evaluate(u.data(), e.data(), J.data())) {
        const Eigen::Map<
            const Eigen::
                Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
            Jm(J.data(), residual.num_residuals(), n);
        Eigen::MatrixXd JtJ = Jm.transpose() * Jm;
        Eigen::VectorXd d = JtJ.diagonal().cwiseSqrt();
        for (int m = 0; m < n; ++m) {
          if (!(d(m) > 0.0)) {
            out.identifiable[m] = false;
            out.identifiability_notes[m] = "the record does not depend on it";
            d(m) = 1.0;
          }
        }
        const Eigen::MatrixXd normalised =
            d.asDiagonal().inverse() * JtJ * d.asDiagonal().inverse();
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(normalised);
        const double largest = eig.eigenvalues().maxCoeff();
        for (int k = 0; k < n; ++k) {
          if (eig.eigenvalues()(k) >= kRankTolerance * largest) continue;
          for (int m = 0; m < n; ++m) {
            if (std::abs(eig.eigenvectors()(m, k)) > kNullDirectionShare) {
              out.identifiable[m] = false;
              out.identifiability_notes[m] =
                  "rank-deficient: the record informs only a combination "
                  "with other parameters";
            }
          }
        }
      }
      out.sigma = sigma;
      for (int m = 0; m < n; ++m) {
        const FreeParameter& f = out.free[m];
        const double value = f.Value(u[m]);
        out.estimate.push_back(value);
        const double var_u = C[m * n + m] * sigma * sigma;
        const double se_u = var_u >= 0.0 ? std::sqrt(var_u) : kNaN;
        const double se = f.Slope(u[m]) * se_u;
        if (f.log_scale) {
          const double se_log = std::log(f.upper / f.lower) * se_u;
          out.ci95.push_back({value * std::exp(-1.96 * se_log),
                              value * std::exp(1.96 * se_log)});
        } else {
          out.ci95.push_back({value - 1.96 * se, value + 1.96 * se});
        }
        if (!out.covariance_ok || !std::isfinite(se)) {
          out.identifiable[m] = false;
          if (out.identifiability_notes[m].empty())
            out.identifiability_notes[m] = "no covariance";
        } else if (se > options.identifiable_relative_error * std::abs(value)) {
          out.identifiable[m] = false;
          if (out.identifiability_notes[m].empty()) {
            char note[96];
            std::snprintf(note,
                          sizeof note,
                          "standard error %.3g %% of the estimate",
                          100.0 * se / std::abs(value));
            out.identifiability_notes[m] = note;
          }
        }
        out.std_error.push_back(out.identifiable[m] ? se : kNaN);
      }
      out.correlation.assign(n, std::vector<double>(n, kNaN));
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          const double denominator = std::sqrt(C[a * n + a] * C[b * n + b]);
          if (denominator > 0.0)
            out.correlation[a][b] = C[a * n + b] / denominator;
        }
      }
    }
  }
  out.loss = ToString(options.loss);
  out.model_check = DiagnoseFit(residual, u, options.model_check);
  for (const std::string& note : out.model_check.notes)
    out.notes.push_back("model check: " + note);
  out.evaluations = evaluations;
  out.params = residual.ParametersAt(u.data());

  // Fit quality in the time domain, full band of the model.
  out.model_record = residual.ModelRecord(u.data());
  const std::array<std::vector<double>, 4>& model = out.model_record;
  for (int i = 0; i < 4; ++i) {
    const std::vector<double>& measured = dataset.record.contact_force[i];
    double mean = 0.0;
    for (double x : measured) mean += x;
    mean /= static_cast<double>(measured.size());
    std::vector<double> difference(measured.size());
    for (std::size_t k = 0; k < measured.size(); ++k)
      difference[k] = measured[k] - model[i][k];
    out.nrmse_time[i] = Rms(difference, 0.0) / Rms(measured, mean);
  }
  out.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return out;
}

}  // namespace railid
