// SPDX-License-Identifier: MIT
// The global stage of Fit: NLopt on the normalised box (fit_stages.h).
#include <cstdio>
#include <exception>
#include <limits>
#include <nlopt.hpp>

#include "railid/identification/fit_stages.h"

namespace railid::fit_internal {
namespace {

struct GlobalData {
  const RecordResidual* residual;
  std::vector<int> dims;  // searched entries of u (not v, dx_irregularity)
  std::vector<double> x;  // the full u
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
  for (unsigned q = 0; q < n; ++q) g->x[g->dims[q]] = x[q];
  double cost = 1e300;
  if (g->residual->Evaluate(
          g->x.data(), g->e.data(), nullptr, ResidualKind::kBandPower)) {
    cost = 0.0;
    for (double r : g->e) cost += 0.5 * r * r;
  }
  if (cost < g->best_cost) {
    g->best_cost = cost;
    g->best = g->x;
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

}  // namespace

void RunGlobalSearch(const RecordResidual& residual,
                     const std::vector<FreeParameter>& free,
                     const FitOptions& options,
                     std::vector<double>* u,
                     GlobalStage* global) {
  GlobalData data;
  data.residual = &residual;
  for (int m = 0; m < static_cast<int>(free.size()); ++m) {
    if (m != residual.speed_index() && m != residual.offset_index())
      data.dims.push_back(m);
  }
  data.x = *u;
  const int n = static_cast<int>(data.dims.size());
  if (n == 0) return;
  data.e.resize(residual.num_residuals(ResidualKind::kBandPower));
  data.options = &options;
  data.best = *u;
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
  std::vector<double> x;
  for (int m : data.dims) x.push_back((*u)[m]);
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // Budget or round-off stops keep the best point seen (data.best).
  }
  *u = data.best;
  global->ran = true;
  global->algorithm = options.algorithm;
  global->evaluations = data.evaluations;
  global->cost = data.best_cost;
  for (std::size_t m = 0; m < free.size(); ++m)
    global->best.push_back(free[m].Value((*u)[m]));
}

}  // namespace railid::fit_internal
