// SPDX-License-Identifier: MIT
#include "railid/data/band.h"

namespace railid {

BandFault CheckBand(const std::array<double, 2>& band_hz,
                    double sample_rate_hz) {
  if (!(band_hz[0] >= 0.0 && band_hz[0] < band_hz[1]))
    return BandFault::kNotOrdered;
  if (!(band_hz[1] <= sample_rate_hz / 2.0)) return BandFault::kAboveNyquist;
  return BandFault::kNone;
}

}  // namespace railid
