// SPDX-License-Identifier: MIT
// Symmetric banded matrices for the time stepping of the finite-element
// engine: the track window's DOF order (fe_track.h) makes M, C, K and the
// effective matrix banded with half-bandwidth 3 (continuous support) or 5
// (discrete), so a band Cholesky factor and band products cost O(n b) per
// step with no indexing overhead (docs/fe-engine.md, "Cost").
#ifndef RAILID_FE_FE_BAND_H_
#define RAILID_FE_FE_BAND_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace railid {

/// Row-major band storage of a symmetric matrix: row i holds columns
/// i - b .. i + b (entries outside the matrix are zero).
class FeBandMatrix {
 public:
  FeBandMatrix() = default;
  /// Copies a symmetric sparse matrix; RAILID_CHECKs that it fits the band.
  FeBandMatrix(const Eigen::SparseMatrix<double>& a, int half_bandwidth);

  int size() const { return n_; }
  int half_bandwidth() const { return b_; }
  /// Entry (i, j) for |i - j| <= b.
  double at(int i, int j) const { return band_[Index(i, j)]; }

  /// y = A x.
  void Multiply(const Eigen::VectorXd& x, Eigen::VectorXd* y) const;
  /// out = A x + B y (B of the same size and bandwidth), in one pass.
  void MultiplyPair(const Eigen::VectorXd& x,
                    const FeBandMatrix& b,
                    const Eigen::VectorXd& y,
                    Eigen::VectorXd* out) const;

 private:
  std::size_t Index(int i, int j) const {
    return static_cast<std::size_t>(i) * (2 * b_ + 1) + (j - i + b_);
  }
  int n_ = 0;
  int b_ = 0;
  std::vector<double> band_;
};

/// Cholesky factor L L^T of a symmetric positive definite band matrix.
class FeBandCholesky {
 public:
  /// Factorises; RAILID_CHECKs positive definiteness.
  void Factorize(const FeBandMatrix& a);
  /// x = A^-1 x in place.
  void SolveInPlace(Eigen::VectorXd* x) const;

 private:
  int n_ = 0;
  int b_ = 0;
  // Row i: L(i, i - b .. i - 1) at [i b .. i b + b - 1] (zero where j < 0).
  std::vector<double> lower_;
  std::vector<double> inverse_diagonal_;  // 1 / L(i, i)
};

/// The largest |i - j| over the stored entries of a.
int HalfBandwidth(const Eigen::SparseMatrix<double>& a);

}  // namespace railid

#endif  // RAILID_FE_FE_BAND_H_
