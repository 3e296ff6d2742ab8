// SPDX-License-Identifier: MIT
// Bluestein's chirp-z FFT beside Eigen's (any_size_fft.h).
#include "railid/numerics/any_size_fft.h"

#include <algorithm>
#include <cstdint>

#include "railid/core/check.h"
#include "railid/core/constants.h"

namespace railid {

using Cx = std::complex<double>;

std::size_t LargestPrimeFactor(std::size_t n) {
  RAILID_CHECK(n >= 1, "n = " << n);
  std::size_t largest = 1;
  for (std::size_t p = 2; p * p <= n; ++p) {
    while (n % p == 0) {
      largest = p;
      n /= p;
    }
  }
  return std::max(largest, n);
}

std::size_t FiveSmoothSize(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n, 1);; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

AnySizeFft::AnySizeFft(std::size_t n, FftAlgorithm algorithm) : n_(n) {
  RAILID_CHECK(n >= 1 && n <= (std::size_t{1} << 29), "FFT length " << n);
  if (n == 1 || (algorithm == FftAlgorithm::kAuto &&
                 LargestPrimeFactor(n) <= kDirectFftMaxPrimeFactor))
    return;
  m_ = FiveSmoothSize(2 * n - 1);
  // e^{-i pi k^2 / n} has period 2n in k^2: reducing k^2 mod 2n exactly in
  // integers keeps the phase at full precision for large k (the phase
  // pi k^2 / n itself would lose ~log10(k^2/n) digits).
  chirp_.resize(n);
  const std::uint64_t two_n = 2 * static_cast<std::uint64_t>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t kk = static_cast<std::uint64_t>(k) * k % two_n;
    // Phase in (-pi, pi]: the smallest argument for sin and cos.
    const double r = kk > n
                         ? static_cast<double>(kk) - static_cast<double>(two_n)
                         : static_cast<double>(kk);
    chirp_[k] = std::polar(1.0, -kPi * r / static_cast<double>(n));
  }
  // The convolution kernel b[m] = conj(chirp[|m|]), |m| < n, wrapped
  // circularly at M, transformed once; 1/M of the inverse folded in.
  std::vector<Cx> b(m_, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    b[k] = std::conj(chirp_[k]);
    if (k > 0) b[m_ - k] = b[k];
  }
  kernel_.resize(m_);
  Eigen::FFT<double> fft;
  fft.impl().fwd(kernel_.data(), b.data(), static_cast<int>(m_));
  const double scale = 1.0 / static_cast<double>(m_);
  for (Cx& c : kernel_) c *= scale;
}

template <typename Input>
void AnySizeFft::ChirpZ(Input input, FftScratch* scratch) const {
  std::vector<Cx>& a = scratch->buffer;
  std::vector<Cx>& spectrum = scratch->spectrum;
  a.assign(m_, 0.0);
  for (std::size_t j = 0; j < n_; ++j) a[j] = input(j) * chirp_[j];
  const int m = static_cast<int>(m_);
  spectrum.resize(m_);
  scratch->fft.impl().fwd(spectrum.data(), a.data(), m);
  for (std::size_t k = 0; k < m_; ++k) spectrum[k] *= kernel_[k];
  scratch->fft.impl().inv(a.data(), spectrum.data(), m);  // unscaled
  for (std::size_t k = 0; k < n_; ++k) a[k] *= chirp_[k];
}

// Length 1 is the identity; kissfft would run a radix-1 butterfly on an
// empty scratch vector.
void AnySizeFft::Forward(const double* x, Cx* X, FftScratch* scratch) const {
  if (n_ == 1) {
    X[0] = x[0];
  } else if (!bluestein()) {
    scratch->fft.fwd(X, x, static_cast<Eigen::Index>(n_));
  } else {
    ChirpZ([x](std::size_t j) { return Cx(x[j]); }, scratch);
    std::copy_n(scratch->buffer.begin(), n_ / 2 + 1, X);
  }
}

// Z = DFT(x + i y): X[k] = (Z[k] + conj(Z[n - k])) / 2 and
// Y[k] = (Z[k] - conj(Z[n - k])) / 2i, the Hermitian and anti-Hermitian
// parts.
void AnySizeFft::Forward(
    const double* x, const double* y, Cx* X, Cx* Y, FftScratch* scratch) const {
  if (!bluestein()) {
    Forward(x, X, scratch);
    Forward(y, Y, scratch);
    return;
  }
  ChirpZ([x, y](std::size_t j) { return Cx(x[j], y[j]); }, scratch);
  const std::vector<Cx>& z = scratch->buffer;
  for (std::size_t k = 0; k <= n_ / 2; ++k) {
    const Cx a = z[k];
    const Cx b = std::conj(z[k == 0 ? 0 : n_ - k]);
    X[k] = 0.5 * (a + b);
    Y[k] = Cx(0.0, -0.5) * (a - b);
  }
}

// x = conj(DFT(conj(X))) / n: the forward chirp serves the inverse. For a
// real x the conjugate of the Hermitian extension is conj(X[j]) up to n/2
// and X[n - j] above.
void AnySizeFft::Inverse(const Cx* X, double* x, FftScratch* scratch) const {
  if (n_ == 1) {
    x[0] = X[0].real();
  } else if (!bluestein()) {
    scratch->fft.inv(x, X, static_cast<Eigen::Index>(n_));
  } else {
    const std::size_t n = n_;
    ChirpZ(
        [X, n](std::size_t j) {
          return j <= n / 2 ? std::conj(X[j]) : X[n - j];
        },
        scratch);
    const double scale = 1.0 / static_cast<double>(n_);
    for (std::size_t k = 0; k < n_; ++k)
      x[k] = scratch->buffer[k].real() * scale;
  }
}

void AnySizeFft::Forward(const Cx* x, Cx* X, FftScratch* scratch) const {
  if (n_ == 1) {
    X[0] = x[0];
  } else if (!bluestein()) {
    scratch->fft.fwd(X, x, static_cast<Eigen::Index>(n_));
  } else {
    ChirpZ([x](std::size_t j) { return x[j]; }, scratch);
    std::copy_n(scratch->buffer.begin(), n_, X);
  }
}

void AnySizeFft::Inverse(const Cx* X, Cx* x, FftScratch* scratch) const {
  if (n_ == 1) {
    x[0] = X[0];
  } else if (!bluestein()) {
    scratch->fft.inv(x, X, static_cast<Eigen::Index>(n_));
  } else {
    ChirpZ([X](std::size_t j) { return std::conj(X[j]); }, scratch);
    const double scale = 1.0 / static_cast<double>(n_);
    for (std::size_t k = 0; k < n_; ++k)
      x[k] = std::conj(scratch->buffer[k]) * scale;
  }
}

const AnySizeFft& FftWorkspace::Plan(std::size_t n) {
  auto it = plans_.find(n);
  if (it == plans_.end()) it = plans_.emplace(n, AnySizeFft(n)).first;
  return it->second;
}

void FftWorkspace::Forward(const std::vector<double>& x, std::vector<Cx>* X) {
  X->resize(x.size() / 2 + 1);
  Plan(x.size()).Forward(x.data(), X->data(), &scratch_);
}

void FftWorkspace::Forward(const std::vector<double>& x,
                           const std::vector<double>& y,
                           std::vector<Cx>* X,
                           std::vector<Cx>* Y) {
  RAILID_CHECK(x.size() == y.size(), x.size() << " and " << y.size());
  X->resize(x.size() / 2 + 1);
  Y->resize(y.size() / 2 + 1);
  Plan(x.size()).Forward(x.data(), y.data(), X->data(), Y->data(), &scratch_);
}

void FftWorkspace::Inverse(const Cx* X, std::size_t n, std::vector<double>* x) {
  x->resize(n);
  Plan(n).Inverse(X, x->data(), &scratch_);
}

void FftWorkspace::Forward(const std::vector<Cx>& x, std::vector<Cx>* X) {
  X->resize(x.size());
  Plan(x.size()).Forward(x.data(), X->data(), &scratch_);
}

void FftWorkspace::Inverse(const std::vector<Cx>& X, std::vector<Cx>* x) {
  x->resize(X.size());
  Plan(X.size()).Inverse(X.data(), x->data(), &scratch_);
}

}  // namespace railid
