// SPDX-License-Identifier: MIT
// The one check of a frequency band [f_lo, f_hi] against a record's sample
// rate, shared by every reader of a band (dataset files, fit and simulate
// options); each caller words the fault for its own input.
#ifndef RAILID_DATA_BAND_H_
#define RAILID_DATA_BAND_H_

#include <array>

namespace railid {

enum class BandFault {
  kNone,          ///< 0 <= f_lo < f_hi <= f_s / 2
  kNotOrdered,    ///< not 0 <= f_lo < f_hi (or not numbers)
  kAboveNyquist,  ///< f_hi above the Nyquist frequency f_s / 2
};

/// The fault of `band_hz` [Hz] for a record sampled at `sample_rate_hz`
/// (infinity: no limit).
BandFault CheckBand(const std::array<double, 2>& band_hz,
                    double sample_rate_hz);

}  // namespace railid

#endif  // RAILID_DATA_BAND_H_
