// SPDX-License-Identifier: MIT
// A sampled profile read as band-limited: r(x) = y((x - x_start) / dx), y
// the interpolant of numerics/band_limited.h of the samples extended by
// zeros beyond the ends, with the spectral weight 1 up to
// kProfilePassFraction of the profile's Nyquist wavenumber pi / dx and a
// C-infinity roll-off to 0 at pi / dx (docs/dataset-format.md). A measured
// profile that was anti-alias filtered before sampling is band-limited
// below its Nyquist wavenumber; linear interpolation attenuates a harmonic
// of wavenumber kappa by sinc^2(kappa dx / 2) (Oppenheim & Schafer,
// Discrete-Time Signal Processing, 3rd ed., sec. 4.6.3), this reading not
// at all below the pass band.
#ifndef RAILID_IRREGULARITY_BAND_LIMITED_PROFILE_H_
#define RAILID_IRREGULARITY_BAND_LIMITED_PROFILE_H_

#include <cstddef>
#include <vector>

#include "railid/irregularity/irregularity.h"
#include "railid/numerics/any_size_fft.h"
#include "railid/numerics/band_limited.h"

namespace railid {

/// Fraction of the profile's Nyquist wavenumber below which the reading is
/// exactly Whittaker-Shannon's. The roll-off above it makes the kernel
/// decay fast, so that the zeros beyond the ends disturb r only within
/// ~BandLimitedMargin samples of them instead of as 1 / distance. The
/// records are exact only below 0.8 of their own Nyquist frequency
/// (response/record.h), which a profile with dx <= v / f_s maps below this.
inline constexpr double kProfilePassFraction = 0.9;

class BandLimitedProfile {
 public:
  explicit BandLimitedProfile(const SampledProfile& profile);

  /// r(x_k) and dr/dx(x_k) for x_k = clamp(x_a + k h, x_lo, x_hi), k <
  /// count, with x_start <= x_lo <= x_hi <= x_end (RAILID_CHECK, rounding
  /// slack aside): positions held at x_lo or x_hi take r there, so callers
  /// hold inputs as the linear path does. The slope is 0 where x_k is at
  /// x_start or x_end (held at the profile's ends, as ProfileSlope past
  /// them). Grid points in between by one chirp-z transform; `slope` may be
  /// null.
  void Sample(double x_a,
              double h,
              std::size_t count,
              double x_lo,
              double x_hi,
              std::vector<double>* r,
              std::vector<double>* slope,
              FftWorkspace* workspace = nullptr) const;

  double x_start() const { return x_start_; }  ///< [m]
  double x_end() const { return x_end_; }      ///< [m]

  /// r(x) and (if slope is not null) dr/dx at one x in [x_start, x_end]
  /// (O(n)).
  double Value(double x, double* slope = nullptr) const;

 private:
  double x_start_ = 0.0;
  double x_end_ = 0.0;
  double dx_ = 0.0;
  BandLimitedInterpolant interpolant_;
};

}  // namespace railid

#endif  // RAILID_IRREGULARITY_BAND_LIMITED_PROFILE_H_
