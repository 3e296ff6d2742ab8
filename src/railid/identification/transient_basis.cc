// SPDX-License-Identifier: MIT
// The transient basis (transient_basis.h).
#include "railid/identification/transient_basis.h"

#include <Eigen/QR>
#include <cmath>

#include "railid/core/check.h"
#include "railid/core/constants.h"

namespace railid {
namespace {

// E_w[k] = sum_{n<N} e^{(w / fs - i 2 pi k / N) n}, the geometric series.
std::complex<double> GeometricDft(std::complex<double> w,
                                  int k,
                                  std::size_t n,
                                  double fs) {
  const double N = static_cast<double>(n);
  const std::complex<double> z =
      std::exp(w / fs - std::complex<double>(0.0, kTwoPi * k / N));
  return (1.0 - std::exp(w * N / fs)) / (1.0 - z);
}

}  // namespace

TransientBasis::TransientBasis(const std::vector<std::complex<double>>& w,
                               const std::vector<int>& band_bins,
                               std::size_t samples,
                               double sample_rate)
    : w_(w), samples_(samples), sample_rate_(sample_rate) {
  for (std::size_t k = 0; k < w_.size(); ++k) {
    RAILID_CHECK(w_[k].real() < 0.0, "a growing mode " << w_[k]);
    mode_.push_back(static_cast<int>(k));
    imaginary_.push_back(false);
    if (w_[k].imag() > 0.0) {
      mode_.push_back(static_cast<int>(k));
      imaginary_.push_back(true);
    }
  }
  functions_ = static_cast<int>(mode_.size());
  const std::size_t bins = band_bins.size();
  if (functions_ == 0) return;
  RAILID_CHECK(2 * bins > static_cast<std::size_t>(functions_),
               "more transient functions than residual components");
  const double scale = std::sqrt(2.0 / static_cast<double>(samples));
  Eigen::MatrixXd basis(2 * bins, functions_);
  for (int c = 0; c < functions_; ++c) {
    const std::complex<double> wk = w_[mode_[c]];
    for (std::size_t b = 0; b < bins; ++b) {
      const std::complex<double> a =
          GeometricDft(wk, band_bins[b], samples, sample_rate);
      const std::complex<double> a_conj =
          GeometricDft(std::conj(wk), band_bins[b], samples, sample_rate);
      const std::complex<double> x =
          imaginary_[c] ? (a - a_conj) / std::complex<double>(0.0, 2.0)
                        : 0.5 * (a + a_conj);
      basis(2 * b, c) = scale * x.real();
      basis(2 * b + 1, c) = scale * x.imag();
    }
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
  q_ = qr.householderQ() * Eigen::MatrixXd::Identity(2 * bins, functions_);
  r_ = qr.matrixQR().topRows(functions_).triangularView<Eigen::Upper>();
}

void TransientBasis::Project(double* block) const {
  if (functions_ == 0) return;
  Eigen::Map<Eigen::VectorXd> x(block, q_.rows());
  const Eigen::VectorXd c = q_.transpose() * x;
  x.noalias() -= q_ * c;
}

std::vector<double> TransientBasis::Fitted(const double* block) const {
  std::vector<double> out(samples_, 0.0);
  if (functions_ == 0) return out;
  const Eigen::Map<const Eigen::VectorXd> x(block, q_.rows());
  // Least-squares amplitudes a = R^-1 Q^T x of the basis functions.
  const Eigen::VectorXd a =
      r_.triangularView<Eigen::Upper>().solve(q_.transpose() * x);
  for (int c = 0; c < functions_; ++c) {
    const std::complex<double> wk = w_[mode_[c]];
    for (std::size_t n = 0; n < samples_; ++n) {
      const std::complex<double> e =
          std::exp(wk * (static_cast<double>(n) / sample_rate_));
      out[n] += a(c) * (imaginary_[c] ? e.imag() : e.real());
    }
  }
  return out;
}

}  // namespace railid
