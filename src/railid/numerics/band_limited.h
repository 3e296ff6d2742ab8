// SPDX-License-Identifier: MIT
// Band-limited interpolation of a uniformly sampled sequence, evaluated on
// another uniform grid of any spacing and offset. The interpolant is a sum
// of the sequence's DFT harmonics (the trigonometric interpolant, Oppenheim
// & Schafer, Discrete-Time Signal Processing, 3rd ed., sec. 4.6 and
// 8.4), and its values at u0 + k step, k < K, are a chirp-z transform of
// the spectrum (Rabiner, Schafer & Rader, "The chirp z-transform
// algorithm", 1969), done in O((n + K) log) by Bluestein's convolution.
// Generic: nothing here knows about railways.
#ifndef RAILID_NUMERICS_BAND_LIMITED_H_
#define RAILID_NUMERICS_BAND_LIMITED_H_

#include <complex>
#include <cstddef>
#include <vector>

#include "railid/numerics/any_size_fft.h"

namespace railid {

/// The smooth step of the spectral weight: 1 for f <= f_pass, 0 for f >=
/// f_stop, b / (a + b) with a = e^{-1/u}, b = e^{-1/(1-u)}, u = (f - f_pass)
/// / (f_stop - f_pass) in between (C-infinity, so the interpolation kernel
/// decays faster than any power; Tu, An Introduction to Manifolds, 2nd ed.,
/// sec. 1.2).
double SmoothSpectralStep(double f, double f_pass, double f_stop);

/// y(u), u in sample units, for samples y[0..n) at u = 0..n-1 extended by
/// zeros on both sides. Its spectrum is the sequence's DTFT times a weight
/// W(f), f in cycles per sample: pass_fraction = 1 gives the Whittaker-
/// Shannon interpolant (W = 1 below f = 1/2, the Nyquist bin split evenly
/// between +1/2 and -1/2, i.e. a cosine); pass_fraction < 1 rolls W off by
/// SmoothSpectralStep from pass_fraction / 2 to 1/2, so the kernel decays
/// fast and a sequence band-limited below pass_fraction / 2 is reproduced
/// up to its ends. It is computed as the trigonometric interpolant of the
/// sequence zero-padded to the period m >= n + margin: exact for |u| and
/// |u - (n - 1)| within that period, up to the kernel's tail beyond
/// `margin` samples (caller's choice; negligible for pass_fraction < 1 at
/// the margin BandLimitedMargin gives).
class BandLimitedInterpolant {
 public:
  BandLimitedInterpolant(const std::vector<double>& y,
                         double pass_fraction,
                         std::size_t margin);

  std::size_t period() const { return m_; }  ///< m (samples)

  /// value[k] = y(u0 + k step) and derivative[k] = dy/du there, k < count
  /// (either may be null). Any u0, step; O((m + count) log) by Bluestein,
  /// a direct sum for a few points.
  void Evaluate(double u0,
                double step,
                std::size_t count,
                double* value,
                double* derivative,
                FftWorkspace* workspace) const;

 private:
  // Re sum_q c_q e^{2 pi i q u / m} (and its u derivative) at one u.
  void EvaluateDirect(double u, double* value, double* derivative) const;

  std::size_t m_ = 0;
  // y(u) = Re sum_{q <= Q} c_q e^{2 pi i q u / m}: c_0 = Y_0 / m, c_q = 2 W
  // Y_q / m, the Nyquist bin W Y_{m/2} / m (the cosine convention).
  std::vector<std::complex<double>> c_;
};

/// The margin at which the kernel of pass_fraction < 1 has decayed to
/// below 1e-13 of the signal (measured, tests/numerics): 150 / (1 -
/// pass_fraction) samples.
std::size_t BandLimitedMargin(double pass_fraction);

}  // namespace railid

#endif  // RAILID_NUMERICS_BAND_LIMITED_H_
