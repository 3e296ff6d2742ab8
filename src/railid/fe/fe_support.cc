// SPDX-License-Identifier: MIT
// Support descriptions of the finite-element engine (fe_support.h); their
// file form is io/fe_support_json.h.
#include "railid/fe/fe_support.h"

#include <algorithm>
#include <cmath>

#include "railid/core/error.h"

namespace railid {

const char* ToString(FeSupportType type) {
  return type == FeSupportType::kContinuous ? "continuous" : "discrete";
}

int FeSupport::SegmentAt(double x) const {
  // Last segment with x_start <= x.
  const auto it = std::upper_bound(
      segments.begin(),
      segments.end(),
      x,
      [](double value, const FeSegment& s) { return value < s.x_start; });
  if (it == segments.begin()) return -1;
  const int index = static_cast<int>(it - segments.begin()) - 1;
  return x < segments[index].x_end ? index : -1;
}

const WinklerValues& FeSupport::WinklerAt(double x) const {
  const int i = SegmentAt(x);
  return i < 0 ? winkler : segments[i].winkler;
}

const RailSeatValues& FeSupport::SeatAt(double x) const {
  const int i = SegmentAt(x);
  return i < 0 ? seat : segments[i].seat;
}

double FeSupport::RailStiffnessPerMetre() const {
  if (type == FeSupportType::kContinuous) {
    double s = winkler.s;
    for (const FeSegment& seg : segments) s = std::max(s, seg.winkler.s);
    return s;
  }
  double kp = seat.pad_stiffness;
  for (const FeSegment& seg : segments)
    kp = std::max(kp, seg.seat.pad_stiffness);
  return kp / spacing;
}

double FeSupport::StaticStiffnessPerMetre() const {
  if (type == FeSupportType::kContinuous) {
    double s = winkler.s;
    for (const FeSegment& seg : segments) s = std::min(s, seg.winkler.s);
    return s;
  }
  const auto series = [this](const RailSeatValues& v) {
    return 1.0 / (spacing * (1.0 / v.pad_stiffness + 1.0 / v.ballast_stiffness +
                             1.0 / v.subgrade_stiffness));
  };
  double s = series(seat);
  for (const FeSegment& seg : segments) s = std::min(s, series(seg.seat));
  return s;
}

FeSupport ContinuousSupport(const Parameters<double>& p) {
  FeSupport out;
  out.type = FeSupportType::kContinuous;
  out.winkler.s = p.track.s;
  out.winkler.k = p.track.k;
  return out;
}

FeSupport DiscreteSupport() {
  FeSupport out;
  out.type = FeSupportType::kDiscrete;
  return out;
}

}  // namespace railid
