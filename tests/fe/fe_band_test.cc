// SPDX-License-Identifier: MIT
// The band matrices and band Cholesky factor of the FE time stepping against
// dense Eigen.
#include "railid/fe/fe_band.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace railid {
namespace fe_band_test {

TEST(FeBand, CholeskySolvesLikeADenseSolver) {
  for (int b : {3, 5, 2}) {
    const int n = 57;
    std::mt19937_64 rng(b);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - b); j < i; ++j) A(i, j) = A(j, i) = u(rng);
      A(i, i) = 4.0 * b;
    }
    const Eigen::SparseMatrix<double> S = A.sparseView();
    ASSERT_EQ(HalfBandwidth(S), b);
    const FeBandMatrix band(S, b);
    FeBandCholesky chol;
    chol.Factorize(band);
    Eigen::VectorXd x = Eigen::VectorXd::Random(n), y = x;
    chol.SolveInPlace(&y);
    EXPECT_LT((A * y - x).norm(), 1e-12 * x.norm());
    Eigen::VectorXd z;
    band.MultiplyPair(x, band, 2 * x, &z);
    EXPECT_LT((z - 3 * A * x).norm(), 1e-12 * z.norm());
  }
}

}  // namespace fe_band_test
}  // namespace railid
