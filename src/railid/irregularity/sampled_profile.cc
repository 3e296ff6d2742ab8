// SPDX-License-Identifier: MIT
// Sampled profiles: the linear interpolation every consumer of a sampled
// irregularity uses (record synthesis, datasets, the fit).
#include <cmath>

#include "railid/core/check.h"
#include "railid/irregularity/irregularity.h"

namespace railid {

const char* ProfileInterpolationName(ProfileInterpolation interpolation) {
  return interpolation == ProfileInterpolation::kBandLimited ? "bandlimited"
                                                             : "linear";
}

double SampledProfile::x_end() const {
  return values.empty() ? x_start
                        : x_start + dx * static_cast<double>(values.size() - 1);
}

double EvaluateProfile(const SampledProfile& profile, double x) {
  const std::size_t n = profile.values.size();
  RAILID_CHECK(n >= 1 && profile.dx > 0.0, "empty profile");
  const double u = (x - profile.x_start) / profile.dx;
  // A rounding slack of a few ulps at the ends: positions computed as
  // x0 + v t + L_i may land a hair outside a grid that covers them exactly.
  const double slack = 1e-9 * (1.0 + static_cast<double>(n));
  RAILID_CHECK(u >= -slack && u <= static_cast<double>(n - 1) + slack,
               "x = " << x << " m outside the profile [" << profile.x_start
                      << ", " << profile.x_end() << "] m");
  if (n == 1) return profile.values[0];
  const double j = std::floor(u);
  if (j < 0.0) return profile.values[0];
  if (j >= static_cast<double>(n - 1)) return profile.values[n - 1];
  const std::size_t k = static_cast<std::size_t>(j);
  const double t = u - j;
  if (t == 0.0) return profile.values[k];
  return profile.values[k] + t * (profile.values[k + 1] - profile.values[k]);
}

double ProfileSlope(const SampledProfile& profile, double x) {
  const std::size_t n = profile.values.size();
  RAILID_CHECK(n >= 1 && profile.dx > 0.0, "empty profile");
  const double u = (x - profile.x_start) / profile.dx;
  if (n == 1 || !(u >= 0.0) || u >= static_cast<double>(n - 1)) return 0.0;
  const std::size_t k = static_cast<std::size_t>(std::floor(u));
  return (profile.values[k + 1] - profile.values[k]) / profile.dx;
}

}  // namespace railid
