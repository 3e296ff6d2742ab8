// SPDX-License-Identifier: MIT
#include "railid/irregularity/band_limited_profile.h"

#include <algorithm>
#include <cmath>

#include "railid/core/check.h"

namespace railid {

BandLimitedProfile::BandLimitedProfile(const SampledProfile& profile)
    : x_start_(profile.x_start),
      x_end_(profile.x_end()),
      dx_(profile.dx),
      interpolant_(profile.values,
                   kProfilePassFraction,
                   BandLimitedMargin(kProfilePassFraction)) {
  RAILID_CHECK(profile.dx > 0.0, "dx " << profile.dx);
}

double BandLimitedProfile::Value(double x, double* slope) const {
  double r = 0.0, d = 0.0;
  interpolant_.Evaluate((x - x_start_) / dx_, 0.0, 1, &r, &d, nullptr);
  if (slope != nullptr) *slope = d / dx_;
  return r;
}

void BandLimitedProfile::Sample(double x_a,
                                double h,
                                std::size_t count,
                                double x_lo,
                                double x_hi,
                                std::vector<double>* r,
                                std::vector<double>* slope,
                                FftWorkspace* workspace) const {
  const double slack = 1e-9 * (std::abs(x_start_) + std::abs(x_end_) + dx_);
  RAILID_CHECK(h > 0.0 && x_lo <= x_hi && x_lo >= x_start_ - slack &&
                   x_hi <= x_end_ + slack,
               "positions [" << x_lo << ", " << x_hi << "] m outside ["
                             << x_start_ << ", " << x_end_ << "] m");
  x_lo = std::max(x_lo, x_start_);
  x_hi = std::min(x_hi, x_end_);
  r->resize(count);
  if (slope != nullptr) slope->resize(count);
  // Grid points strictly inside (x_lo, x_hi) are [begin, end).
  const auto position = [&](std::size_t k) {
    return x_a + static_cast<double>(k) * h;
  };
  std::size_t begin = static_cast<std::size_t>(
      std::clamp(std::floor((x_lo - x_a) / h), 0.0, double(count)));
  while (begin < count && position(begin) <= x_lo) ++begin;
  while (begin > 0 && position(begin - 1) > x_lo) --begin;
  std::size_t end = static_cast<std::size_t>(
      std::clamp(std::ceil((x_hi - x_a) / h), double(begin), double(count)));
  while (end > begin && position(end - 1) >= x_hi) --end;
  while (end < count && position(end) < x_hi) ++end;
  if (end > begin) {
    std::vector<double> d(slope != nullptr ? end - begin : 0);
    interpolant_.Evaluate((position(begin) - x_start_) / dx_,
                          h / dx_,
                          end - begin,
                          r->data() + begin,
                          slope != nullptr ? d.data() : nullptr,
                          workspace);
    if (slope != nullptr) {
      for (std::size_t k = begin; k < end; ++k)
        (*slope)[k] = d[k - begin] / dx_;
    }
  }
  // Held positions: r there, and no slope at the profile's own ends.
  const auto hold = [&](double x, std::size_t from, std::size_t to) {
    if (from >= to) return;
    double s = 0.0;
    const double value = Value(x, &s);
    if (x <= x_start_ || x >= x_end_) s = 0.0;
    for (std::size_t k = from; k < to; ++k) {
      (*r)[k] = value;
      if (slope != nullptr) (*slope)[k] = s;
    }
  };
  hold(x_lo, 0, begin);
  hold(x_hi, end, count);
}

}  // namespace railid
