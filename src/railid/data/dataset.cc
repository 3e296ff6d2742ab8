// SPDX-License-Identifier: MIT
#include "railid/data/dataset.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/core/format.h"

namespace railid {
namespace {

// The span [lo, hi] of the wheel positions x0 + v t + L_i, t in [-lead_in,
// duration].
std::array<double, 2> WheelSpan(const Dataset& dataset, double lead_in) {
  const DerivedQuantities<double> d = Derive(dataset.params);
  const auto [l_min, l_max] = std::minmax_element(d.L.begin(), d.L.end());
  const double v = dataset.params.v;
  const double x0 = dataset.record.x0;
  return {x0 - v * lead_in + *l_min,
          x0 + v * dataset.record.duration() + *l_max};
}

}  // namespace

double ForceRecord::duration() const {
  const std::size_t n = size();
  return n < 2 ? 0.0 : static_cast<double>(n - 1) / sample_rate;
}

void RequireIrregularityCoverage(const Dataset& dataset,
                                 double lead_in,
                                 const std::string& purpose) {
  RAILID_CHECK(std::isfinite(lead_in) && lead_in >= 0.0,
               "lead_in = " << lead_in);
  const JsonPath at{dataset.file, "/irregularity"};
  const auto [need_lo, need_hi] = WheelSpan(dataset, lead_in);
  const std::string times = "t in [" + FormatNumber(0.0 - lead_in) + ", " +
                            FormatNumber(dataset.record.duration()) +
                            "] s";
  const std::string span =
      "[" + FormatNumber(need_lo) + ", " + FormatNumber(need_hi) + "] m";
  if (!dataset.irregularity) {
    at.Fail(purpose +
            " needs the rail irregularity, but the dataset has no "
            "\"irregularity\" block: add {\"x_start\", \"dx\", \"values\"} "
            "in m covering the wheel positions x0 + v t + L_i for " +
            times + ", i.e. x = " + span);
  }
  const SampledProfile& profile = *dataset.irregularity;
  const double x_end = profile.x_end();
  // Rounding slack, below EvaluateProfile's, so that every position that
  // passes can be evaluated.
  const double slack = 1e-9 * profile.dx;
  const double short_start = profile.x_start - need_lo;
  const double short_end = need_hi - x_end;
  std::string shortfall;
  if (short_start > slack) {
    shortfall += FormatNumber(short_start) + " m short at the start";
  }
  if (short_end > slack) {
    shortfall += (shortfall.empty() ? "" : " and ") + FormatNumber(short_end) +
                 " m short at the end";
  }
  if (shortfall.empty()) return;
  at.Fail("the irregularity covers x = [" + FormatNumber(profile.x_start) +
          ", " + FormatNumber(x_end) + "] m, but " + purpose +
          " needs the wheel positions x0 + v t + L_i for " + times +
          ", x = " + span + ": it is " + shortfall);
}

ContactMinimum SmallestContactForce(
    const std::array<std::vector<double>, 4>& contact_force,
    double sample_rate) {
  ContactMinimum out;
  out.force = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (std::size_t n = 0; n < contact_force[i].size(); ++n) {
      if (contact_force[i][n] < out.force) {
        out.force = contact_force[i][n];
        out.wheel = i + 1;
        out.t = static_cast<double>(n) / sample_rate;
      }
    }
  }
  return out;
}

std::string DescribeDatasetCapabilities(const Dataset& dataset) {
  if (dataset.irregularity) return "";
  return "no irregularity: the record can be plotted and its spectra "
         "estimated, but fitting needs the irregularity (a fit without it "
         "comes in a later version)";
}

}  // namespace railid
