// SPDX-License-Identifier: MIT
// The build links the libraries the later stages need, in the right flavour:
// NLopt's C++ build (the C build lacks GN_AGS and GD_STOGO) and Ceres 2.1.
#include <gtest/gtest.h>

#include <nlopt.hpp>
#include <string>
#include <vector>

#include "ceres/ceres.h"

namespace dependencies_test {

TEST(Dependencies, NloptIsTheCxxBuild) {
  nlopt::opt ags(nlopt::GN_AGS, 2);
  EXPECT_EQ(std::string(ags.get_algorithm_name()).find("NOT COMPILED"),
            std::string::npos);
  nlopt::opt stogo(nlopt::GD_STOGO, 2);
  EXPECT_EQ(std::string(stogo.get_algorithm_name()).find("NOT COMPILED"),
            std::string::npos);
}

double Quadratic(unsigned, const double* x, double*, void*) {
  return (x[0] - 1.5) * (x[0] - 1.5) + (x[1] + 0.5) * (x[1] + 0.5);
}

TEST(Dependencies, NloptMinimisesAQuadratic) {
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_min_objective(Quadratic, nullptr);
  opt.set_lower_bounds({-5, -5});
  opt.set_upper_bounds({5, 5});
  opt.set_xtol_rel(1e-10);
  std::vector<double> x = {0, 0};
  double f = 0;
  opt.optimize(x, f);
  EXPECT_NEAR(x[0], 1.5, 1e-6);
  EXPECT_NEAR(x[1], -0.5, 1e-6);
}

struct Residual {
  template <typename T>
  bool operator()(const T* const x, T* r) const {
    r[0] = T(10.0) - x[0];
    return true;
  }
};

TEST(Dependencies, CeresSolvesAOneParameterProblem) {
  double x = 0.5;
  ceres::Problem problem;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<Residual, 1, 1>(new Residual),
      nullptr,
      &x);
  ceres::Solver::Options options;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  EXPECT_TRUE(summary.IsSolutionUsable());
  EXPECT_NEAR(x, 10.0, 1e-6);
}

}  // namespace dependencies_test
