// SPDX-License-Identifier: MIT
// Discrete Fourier transforms of any length n in O(n log n). Eigen's FFT
// (kissfft) is fast for lengths whose prime factors are small, but it does a
// prime factor p in O(n p), so a prime n costs O(n^2). AnySizeFft hands the
// smooth lengths to Eigen's FFT and does the others by Bluestein's chirp-z
// algorithm (L. I. Bluestein, "A linear filtering approach to the
// computation of the discrete Fourier transform", IEEE Trans. Audio
// Electroacoust. 18, 1970; Rabiner, Schafer & Rader, "The chirp
// z-transform algorithm", 1969): with jk = (j^2 + k^2 - (k - j)^2) / 2 the
// DFT is a convolution with the chirp e^{i pi m^2 / n}, done circularly at
// a fast length M >= 2n - 1. Generic: nothing here knows about railways.
//
// Conventions are those of Eigen::FFT<double> with the HalfSpectrum flag:
// X[k] = sum_j x[j] e^{-2 pi i j k / n} unscaled, the inverse scaled by 1/n,
// real signals with the n/2 + 1 bins k = 0..floor(n/2).
#ifndef RAILID_NUMERICS_ANY_SIZE_FFT_H_
#define RAILID_NUMERICS_ANY_SIZE_FFT_H_

#include <complex>
#include <cstddef>
#include <map>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace railid {

/// Lengths whose largest prime factor is at most this go to Eigen's FFT
/// directly; above it Bluestein is faster (measured, docs/performance.md).
constexpr std::size_t kDirectFftMaxPrimeFactor = 37;

/// The largest prime factor of n >= 2 (1 for n = 1).
std::size_t LargestPrimeFactor(std::size_t n);

/// The smallest 2^a 3^b 5^c >= n (kissfft's fastest lengths).
std::size_t FiveSmoothSize(std::size_t n);

/// What running a plan writes: Eigen's FFT object (kissfft builds its plans
/// in it on first use of a length and uses its buffers on every call) and
/// Bluestein's two convolution buffers of length M. One per thread.
struct FftScratch {
  FftScratch() { fft.SetFlag(Eigen::FFT<double>::HalfSpectrum); }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> buffer;    // the signal, then its DFT
  std::vector<std::complex<double>> spectrum;  // the convolution's spectrum
};

enum class FftAlgorithm {
  kAuto,       ///< Eigen's FFT up to kDirectFftMaxPrimeFactor, else Bluestein
  kBluestein,  ///< always Bluestein (n >= 2; for tests and benchmarks)
};

/// The transforms of one length n >= 1. Immutable after construction, so one
/// plan serves any number of threads, each with its own FftScratch.
class AnySizeFft {
 public:
  explicit AnySizeFft(std::size_t n,
                      FftAlgorithm algorithm = FftAlgorithm::kAuto);

  std::size_t size() const { return n_; }
  /// True where the plan uses Bluestein's algorithm (else Eigen's FFT).
  bool bluestein() const { return m_ > 0; }
  /// Bluestein's convolution length M (0 for a direct plan).
  std::size_t convolution_size() const { return m_; }

  /// x[0..n) real -> X[0..n/2] (unscaled).
  void Forward(const double* x,
               std::complex<double>* X,
               FftScratch* scratch) const;
  /// Two real signals of this length: the half spectra of x and y. A
  /// Bluestein plan transforms x + i y once and separates the two by
  /// symmetry (half the work of two calls); a direct plan makes two calls.
  void Forward(const double* x,
               const double* y,
               std::complex<double>* X,
               std::complex<double>* Y,
               FftScratch* scratch) const;
  /// X[0..n/2] -> x[0..n) = (1/n) sum_k X[k] e^{2 pi i j k / n}, the other
  /// bins the conjugates X[n - k] (the imaginary parts of X[0] and of the
  /// Nyquist bin drop out, as in Eigen).
  void Inverse(const std::complex<double>* X,
               double* x,
               FftScratch* scratch) const;
  /// Complex to complex, all n bins: unscaled forward, inverse over 1/n.
  void Forward(const std::complex<double>* x,
               std::complex<double>* X,
               FftScratch* scratch) const;
  void Inverse(const std::complex<double>* X,
               std::complex<double>* x,
               FftScratch* scratch) const;

 private:
  // The DFT of y[j] = input(j), j < n, by the chirp convolution, left in
  // scratch->buffer[0..n).
  template <typename Input>
  void ChirpZ(Input input, FftScratch* scratch) const;

  std::size_t n_ = 0;
  std::size_t m_ = 0;
  std::vector<std::complex<double>> chirp_;   // e^{-i pi k^2 / n}, k < n
  std::vector<std::complex<double>> kernel_;  // DFT_M of conj(chirp), / M
};

/// Plans by length and one thread's scratch: a caller that keeps its
/// workspace across calls keeps its plans (a Bluestein plan costs about one
/// transform to make). Not thread-safe: one per thread.
class FftWorkspace {
 public:
  const AnySizeFft& Plan(std::size_t n);

  /// X = half spectrum of x (resized to x.size() / 2 + 1).
  void Forward(const std::vector<double>& x,
               std::vector<std::complex<double>>* X);
  /// Two real signals of one length (AnySizeFft's pair transform).
  void Forward(const std::vector<double>& x,
               const std::vector<double>& y,
               std::vector<std::complex<double>>* X,
               std::vector<std::complex<double>>* Y);
  /// x = the n real samples of the half spectrum X[0..n/2] (x resized to n).
  void Inverse(const std::complex<double>* X,
               std::size_t n,
               std::vector<double>* x);
  /// Complex, all bins (X resized to x.size()).
  void Forward(const std::vector<std::complex<double>>& x,
               std::vector<std::complex<double>>* X);
  void Inverse(const std::vector<std::complex<double>>& X,
               std::vector<std::complex<double>>* x);

 private:
  std::map<std::size_t, AnySizeFft> plans_;
  FftScratch scratch_;
};

}  // namespace railid

#endif  // RAILID_NUMERICS_ANY_SIZE_FFT_H_
