// SPDX-License-Identifier: MIT
// A band-limited rail profile known in closed form: a sum of harmonics with
// wavelengths from 20 m down to 2 dx / 0.85 (below 0.9 of the Nyquist
// wavenumber of the grid dx, where the band-limited reading is exact),
// amplitudes rising with wavelength like a track PSD's. The second
// synthesis path of the band-limited tests: records from the function
// itself against records from its samples.
#ifndef RAILID_TESTS_TESTING_HARMONIC_PROFILE_H_
#define RAILID_TESTS_TESTING_HARMONIC_PROFILE_H_

#include <cmath>
#include <cstddef>
#include <vector>

#include "railid/core/constants.h"
#include "railid/irregularity/irregularity.h"

namespace railid {
namespace testing {

struct HarmonicProfile {
  std::vector<double> amplitude, wavenumber, phase;

  explicit HarmonicProfile(double dx, int terms = 48) {
    const double longest = 20.0, shortest = 2.0 * dx / 0.85;
    for (int m = 0; m < terms; ++m) {
      const double lambda =
          longest * std::pow(shortest / longest, m / (terms - 1.0));
      amplitude.push_back(1e-5 * std::pow(lambda, 0.75));
      wavenumber.push_back(2.0 * kPi / lambda);
      phase.push_back(2.399963 * m);  // golden angle: no two alike
    }
  }

  double operator()(double x) const {
    double r = 0.0;
    for (std::size_t m = 0; m < amplitude.size(); ++m)
      r += amplitude[m] * std::cos(wavenumber[m] * x + phase[m]);
    return r;
  }

  /// Its samples at x_start + j dx, j < n.
  SampledProfile Sample(double x_start,
                        double dx,
                        std::size_t n,
                        ProfileInterpolation interpolation) const {
    SampledProfile p{x_start, dx, {}, interpolation};
    p.values.reserve(n);
    for (std::size_t j = 0; j < n; ++j)
      p.values.push_back((*this)(x_start + static_cast<double>(j) * dx));
    return p;
  }
};

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTS_TESTING_HARMONIC_PROFILE_H_
