// SPDX-License-Identifier: MIT
// Band matrices and their Cholesky factor (fe_band.h).
#include "railid/fe/fe_band.h"

#include <algorithm>
#include <cmath>

#include "railid/core/check.h"

namespace railid {

int HalfBandwidth(const Eigen::SparseMatrix<double>& a) {
  int b = 0;
  for (int k = 0; k < a.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it) {
      b = std::max(b, static_cast<int>(std::abs(it.row() - it.col())));
    }
  }
  return b;
}

FeBandMatrix::FeBandMatrix(const Eigen::SparseMatrix<double>& a,
                           int half_bandwidth)
    : n_(static_cast<int>(a.rows())), b_(half_bandwidth) {
  RAILID_CHECK(a.rows() == a.cols(), "square matrix");
  band_.assign(static_cast<std::size_t>(n_) * (2 * b_ + 1), 0.0);
  for (int k = 0; k < a.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it) {
      const int i = static_cast<int>(it.row()), j = static_cast<int>(it.col());
      RAILID_CHECK(std::abs(i - j) <= b_, "entry outside the band");
      band_[Index(i, j)] = it.value();
    }
  }
}

namespace {

// out_i = sum_k a_ik x_k + b_ik y_k over the band; B is the compile-time
// bandwidth (the engine's 3 and 5) or 0 for any (then `b` is used).
template <int B>
void PairKernel(int n,
                int b_runtime,
                const double* a,
                const double* x,
                const double* bm,
                const double* y,
                double* out) {
  const int b = B > 0 ? B : b_runtime;
  const int w = 2 * b + 1;
  for (int i = 0; i < n; ++i) {
    const double* ra = a + static_cast<std::size_t>(i) * w;
    const double* rb = bm + static_cast<std::size_t>(i) * w;
    double sum = 0.0;
    if (i >= b && i + b < n) {
      const double* xs = x + (i - b);
      const double* ys = y + (i - b);
      for (int k = 0; k < w; ++k) sum += ra[k] * xs[k] + rb[k] * ys[k];
    } else {
      const int lo = std::max(0, i - b), hi = std::min(n - 1, i + b);
      for (int j = lo; j <= hi; ++j)
        sum += ra[j - i + b] * x[j] + rb[j - i + b] * y[j];
    }
    out[i] = sum;
  }
}

template <int B>
void SolveKernel(int n,
                 int b_runtime,
                 const double* lower,
                 const double* inverse_diagonal,
                 double* v) {
  const int b = B > 0 ? B : b_runtime;
  for (int i = 0; i < n; ++i) {
    const double* row = lower + static_cast<std::size_t>(i) * b;
    double sum = v[i];
    if (i >= b) {
      const double* vs = v + (i - b);
      for (int k = 0; k < b; ++k) sum -= row[k] * vs[k];
    } else {
      for (int k = b - i; k < b; ++k) sum -= row[k] * v[i - b + k];
    }
    v[i] = sum * inverse_diagonal[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    const double* row = lower + static_cast<std::size_t>(i) * b;
    const double vi = v[i] * inverse_diagonal[i];
    v[i] = vi;
    const int k0 = i >= b ? 0 : b - i;
    for (int k = k0; k < b; ++k) v[i - b + k] -= row[k] * vi;
  }
}

}  // namespace

void FeBandMatrix::Multiply(const Eigen::VectorXd& x,
                            Eigen::VectorXd* y) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n_);
  MultiplyPair(x, *this, zero, y);
}

void FeBandMatrix::MultiplyPair(const Eigen::VectorXd& x,
                                const FeBandMatrix& b,
                                const Eigen::VectorXd& y,
                                Eigen::VectorXd* out) const {
  RAILID_CHECK(b.n_ == n_ && b.b_ == b_, "band matrices differ in shape");
  out->resize(n_);
  const double* ba = band_.data();
  const double* bb = b.band_.data();
  if (b_ == 3) {
    PairKernel<3>(n_, b_, ba, x.data(), bb, y.data(), out->data());
  } else if (b_ == 5) {
    PairKernel<5>(n_, b_, ba, x.data(), bb, y.data(), out->data());
  } else {
    PairKernel<0>(n_, b_, ba, x.data(), bb, y.data(), out->data());
  }
}

void FeBandCholesky::Factorize(const FeBandMatrix& a) {
  n_ = a.size();
  b_ = a.half_bandwidth();
  lower_.assign(static_cast<std::size_t>(n_) * b_, 0.0);
  inverse_diagonal_.assign(n_, 0.0);
  std::vector<double> diagonal(n_, 0.0);
  // L(i, j) for j < i at [i b + (j - i + b)].
  const auto L = [this](int i, int j) -> double& {
    return lower_[static_cast<std::size_t>(i) * b_ + (j - i + b_)];
  };
  for (int i = 0; i < n_; ++i) {
    const int lo = std::max(0, i - b_);
    for (int j = lo; j <= i; ++j) {
      double sum = a.at(i, j);
      for (int k = std::max(lo, j - b_); k < j; ++k) sum -= L(i, k) * L(j, k);
      if (j == i) {
        RAILID_CHECK(sum > 0.0, "band matrix not positive definite at " << i);
        diagonal[i] = std::sqrt(sum);
        inverse_diagonal_[i] = 1.0 / diagonal[i];
      } else {
        L(i, j) = sum / diagonal[j];
      }
    }
  }
}

void FeBandCholesky::SolveInPlace(Eigen::VectorXd* x) const {
  RAILID_CHECK(x->size() == n_, "size " << x->size());
  if (b_ == 3) {
    SolveKernel<3>(n_, b_, lower_.data(), inverse_diagonal_.data(), x->data());
  } else if (b_ == 5) {
    SolveKernel<5>(n_, b_, lower_.data(), inverse_diagonal_.data(), x->data());
  } else {
    SolveKernel<0>(n_, b_, lower_.data(), inverse_diagonal_.data(), x->data());
  }
}

}  // namespace railid
