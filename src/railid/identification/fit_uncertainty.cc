// SPDX-License-Identifier: MIT
// The uncertainty stage of Fit: covariance, rank analysis, intervals and
// correlations at the optimum (fit_stages.h).
#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "railid/identification/fit_stages.h"

namespace railid::fit_internal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Eigenvalues of the normalised J^T J below this fraction of the largest
// mark directions the record does not inform.
constexpr double kRankTolerance = 1e-10;
// Components of such a direction above this magnitude name its parameters.
constexpr double kNullDirectionShare = 0.3;

// Covariance of u (unit-variance residuals) into `C` (n x n, row-major).
bool Covariance(ceres::Problem* problem,
                std::vector<double>& u,
                std::vector<double>* C) {
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.null_space_rank = -1;
  covariance_options.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {
      {u.data(), u.data()}};
  return covariance.Compute(blocks, problem) &&
         covariance.GetCovarianceBlock(u.data(), u.data(), C->data());
}

// Own rank analysis of J^T J with unit-normalised columns, to name the
// parameters the record cannot inform.
void RankAnalysis(const RecordResidual& residual,
                  const std::vector<double>& u,
                  Uncertainty* out) {
  const int n = static_cast<int>(u.size());
  std::vector<double> e(residual.num_residuals());
  std::vector<double> J(residual.num_residuals() * n);
  out->identifiable.assign(n, true);
  out->identifiability_notes.assign(n, "");
  if (!residual.Evaluate(u.data(), e.data(), J.data())) return;
  const Eigen::Map<
      const Eigen::
          Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
      Jm(J.data(), residual.num_residuals(), n);
  Eigen::MatrixXd JtJ = Jm.transpose() * Jm;
  Eigen::VectorXd d = JtJ.diagonal().cwiseSqrt();
  for (int m = 0; m < n; ++m) {
    if (!(d(m) > 0.0)) {
      out->identifiable[m] = false;
      out->identifiability_notes[m] = "the record does not depend on it";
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
        out->identifiable[m] = false;
        out->identifiability_notes[m] =
            "rank-deficient: the record informs only a combination "
            "with other parameters";
      }
    }
  }
}

// Standard errors and 95 % intervals from the covariance `C` of u; a
// parameter without a finite error, or with one above
// `identifiable_relative_error` of its value, is not identifiable.
void Intervals(const std::vector<FreeParameter>& free,
               const std::vector<double>& u,
               const std::vector<double>& C,
               const std::vector<double>& estimate,
               double identifiable_relative_error,
               Uncertainty* out) {
  const int n = static_cast<int>(free.size());
  const double sigma = out->sigma;
  for (int m = 0; m < n; ++m) {
    const FreeParameter& f = free[m];
    const double value = estimate[m];
    const double var_u = C[m * n + m] * sigma * sigma;
    const double se_u = var_u >= 0.0 ? std::sqrt(var_u) : kNaN;
    const double se = f.Slope(u[m]) * se_u;
    if (f.log_scale) {
      const double se_log = std::log(f.upper / f.lower) * se_u;
      out->ci95.push_back(
          {value * std::exp(-1.96 * se_log), value * std::exp(1.96 * se_log)});
    } else {
      out->ci95.push_back({value - 1.96 * se, value + 1.96 * se});
    }
    std::string& note = out->identifiability_notes[m];
    if (!out->covariance_ok || !std::isfinite(se)) {
      out->identifiable[m] = false;
      if (note.empty()) note = "no covariance";
    } else if (se > identifiable_relative_error * std::abs(value)) {
      out->identifiable[m] = false;
      if (note.empty()) {
        char text[96];
        std::snprintf(text,
                      sizeof text,
                      "standard error %.3g %% of the estimate",
                      100.0 * se / std::abs(value));
        note = text;
      }
    }
    out->std_error.push_back(out->identifiable[m] ? se : kNaN);
  }
}

std::vector<std::vector<double>> Correlation(const std::vector<double>& C,
                                             int n) {
  std::vector<std::vector<double>> out(n, std::vector<double>(n, kNaN));
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double denominator = std::sqrt(C[a * n + a] * C[b * n + b]);
      if (denominator > 0.0) out[a][b] = C[a * n + b] / denominator;
    }
  }
  return out;
}

}  // namespace

Uncertainty EstimateUncertainty(ceres::Problem* problem,
                                const RecordResidual& residual,
                                const std::vector<FreeParameter>& free,
                                std::vector<double>& u,
                                double sigma,
                                double identifiable_relative_error,
                                const std::vector<double>& estimate) {
  const int n = static_cast<int>(free.size());
  Uncertainty out;
  std::vector<double> C(n * n, kNaN);
  out.covariance_ok = Covariance(problem, u, &C);
  RankAnalysis(residual, u, &out);
  out.sigma = sigma;
  Intervals(free, u, C, estimate, identifiable_relative_error, &out);
  out.correlation = Correlation(C, n);
  return out;
}

}  // namespace railid::fit_internal
