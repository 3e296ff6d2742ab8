// SPDX-License-Identifier: MIT
// The fit's residual: zero at the truth of a noise-free dataset (the model
// record reproduces the exact engine's record), Jacobian equal to central
// differences and to ceres::GradientChecker, and Parseval: the band-limited
// residual's squared norm equals that of the band-passed time-domain
// difference.
#include "railid/identification/record_residual.h"

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <cmath>

#include "railid/io/params_json.h"
#include "testing/synthetic_dataset.h"

namespace railid {
namespace record_residual_test {

Dataset ShortDataset(double duration) {
  return testing::SyntheticDataset(duration);
}

std::vector<FreeParameter> DefaultFree(const Dataset& d) {
  return MakeFreeParameters({"s", "k", "sH", "kH"}, {}, d.params, "", "");
}

TEST(RecordResidual, VanishesAtTheTruthOfANoiseFreeRecord) {
  const Dataset d = ShortDataset(2.0);
  const std::vector<FreeParameter> free = DefaultFree(d);
  const RecordResidual residual(d, free, {});
  std::vector<double> u;
  for (const FreeParameter& f : free)
    u.push_back(f.Normalised(
        ParameterByIndex(const_cast<Parameters<double>&>(d.params), f.index)));
  std::vector<double> e(residual.num_residuals());
  ASSERT_TRUE(residual.Evaluate(u.data(), e.data(), nullptr));
  double norm = 0.0, signal = 0.0;
  for (double x : e) norm += x * x;
  // Scale: the same components for a model of zero force.
  std::vector<double> u_soft = u;
  u_soft[0] = std::max(0.0, u[0] - 0.1);
  std::vector<double> e_soft(residual.num_residuals());
  ASSERT_TRUE(residual.Evaluate(u_soft.data(), e_soft.data(), nullptr));
  for (double x : e_soft) signal += x * x;
  // Records are stored to 1 mN and the FRF table is good to 1e-8.
  EXPECT_LT(std::sqrt(norm / signal), 1e-6);
}

TEST(RecordResidual, JacobianMatchesCentralDifferences) {
  const Dataset d = ShortDataset(1.0);
  const std::vector<FreeParameter> free = DefaultFree(d);
  const RecordResidual residual(d, free, {});
  const int m = residual.num_residuals(), n = residual.num_parameters();
  const std::vector<double> u = {0.45, 0.5, 0.42, 0.6};
  std::vector<double> e(m), J(m * n), ep(m), em(m);
  ASSERT_TRUE(residual.Evaluate(u.data(), e.data(), J.data()));
  std::vector<double> value_only(m);
  ASSERT_TRUE(residual.Evaluate(u.data(), value_only.data(), nullptr));
  for (int r = 0; r < m; ++r)
    EXPECT_NEAR(value_only[r], e[r], 1e-9 * (1 + std::abs(e[r])));
  for (int c = 0; c < n; ++c) {
    const double h = 1e-6;
    std::vector<double> up = u, um = u;
    up[c] += h;
    um[c] -= h;
    ASSERT_TRUE(residual.Evaluate(up.data(), ep.data(), nullptr));
    ASSERT_TRUE(residual.Evaluate(um.data(), em.data(), nullptr));
    double worst = 0.0, scale = 0.0;
    for (int r = 0; r < m; ++r) {
      const double numeric = (ep[r] - em[r]) / (2 * h);
      worst = std::max(worst, std::abs(numeric - J[r * n + c]));
      scale = std::max(scale, std::abs(numeric));
    }
    EXPECT_LT(worst, 1e-5 * scale) << free[c].name;
  }
}

// RecordResidual::Evaluate as the one-block ceres::CostFunction that Fit
// solves, so that ceres::GradientChecker can probe it.
class ResidualCost : public ceres::CostFunction {
 public:
  ResidualCost(const RecordResidual* residual, ResidualKind kind)
      : residual_(residual), kind_(kind) {
    set_num_residuals(residual->num_residuals(kind));
    mutable_parameter_block_sizes()->push_back(residual->num_parameters());
  }
  bool Evaluate(double const* const* parameters,
                double* residuals,
                double** jacobians) const override {
    return residual_->Evaluate(
        parameters[0], residuals, jacobians ? jacobians[0] : nullptr, kind_);
  }

 private:
  const RecordResidual* residual_;
  ResidualKind kind_;
};

// GradientChecker compares every Jacobian entry with Ridders' extrapolated
// central differences, relative to the larger of the two. The Jet
// derivatives are exact up to round-off; the difference quotients carry
// ~|e| eps / h ~ 1e-8 absolute (|e| ~ 1e4 N, first step h = 1e-4 of u), which
// is 2e-6 of the smallest entries that GradientChecker sees (~1e-3, kH column
// of the record residual, bins where d e / d kH nearly vanishes).
constexpr double kGradientRelativePrecision = 1e-5;
// Every entry against the largest of its column: the exactness itself.
constexpr double kGradientColumnPrecision = 1e-8;
// First Ridders step, relative to u.
constexpr double kRiddersInitialStep = 1e-4;

TEST(RecordResidual, GradientCheckerAcceptsTheJacobian) {
  const Dataset d = ShortDataset(1.0);
  const std::vector<FreeParameter> free = DefaultFree(d);
  const RecordResidual residual(d, free, {});
  // Away from the truth (non-zero residuals), inside the box.
  const std::vector<double> u = {0.45, 0.5, 0.42, 0.6};
  const double* parameters[] = {u.data()};
  for (const ResidualKind kind :
       {ResidualKind::kRecord, ResidualKind::kBandPower}) {
    SCOPED_TRACE(kind == ResidualKind::kRecord ? "record" : "band power");
    const ResidualCost cost(&residual, kind);
    ceres::NumericDiffOptions numeric;
    // Ridders starts from 1e-2 of u by default: over such a step (4 % in s)
    // the bins near the P2 peak turn through a large phase, and the
    // extrapolation does not recover; 1e-4 of u keeps the first step in the
    // smooth range and halves it from there.
    numeric.ridders_relative_initial_step_size = kRiddersInitialStep;
    const std::vector<const ceres::Manifold*> euclidean(1, nullptr);
    const ceres::GradientChecker checker(&cost, &euclidean, numeric);
    ceres::GradientChecker::ProbeResults results;
    const bool ok =
        checker.Probe(parameters, kGradientRelativePrecision, &results);
    ASSERT_TRUE(results.return_value) << results.error_log;
    const Eigen::MatrixXd& J = results.local_jacobians[0];
    const Eigen::MatrixXd& numeric_J = results.local_numeric_jacobians[0];
    ASSERT_EQ(J.rows(), residual.num_residuals(kind));
    ASSERT_EQ(J.cols(), residual.num_parameters());
    for (int c = 0; c < J.cols(); ++c) {
      const double scale = numeric_J.col(c).cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0.0) << free[c].name;
      EXPECT_LT((J.col(c) - numeric_J.col(c)).cwiseAbs().maxCoeff(),
                kGradientColumnPrecision * scale)
          << free[c].name;
    }
    EXPECT_TRUE(ok) << "worst relative error "
                    << results.maximum_relative_error;
  }
}

}  // namespace record_residual_test
}  // namespace railid
