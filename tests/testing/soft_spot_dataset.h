// SPDX-License-Identifier: MIT
// A 2 km record with a soft spot, from the finite-element engine on a
// continuous Winkler support whose s varies along the line (so the truth is
// exactly s(x)): the Manchester coach at 50 m/s (s = 9e7 N/m^2, kH = 5e4
// N s/m), the bundled German low + rail roughness profile, 256 Hz, 2 %
// noise. s drops abruptly to 4.5e7 N/m^2 at x = 900 m and, after 200 m of
// soft track, comes back up over a 50 m linear transition 1100-1150 m (ten
// 5 m steps at the values of their midpoints). Carbody-centre positions
// 0-2000 m. The FE run takes ~5 s on one core.
#ifndef RAILID_TESTING_SOFT_SPOT_DATASET_H_
#define RAILID_TESTING_SOFT_SPOT_DATASET_H_

#include <variant>

#include "railid/fe/fe_support.h"
#include "railid/io/irregularity_json.h"
#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"

namespace railid {
namespace testing {

inline constexpr double kSoftSpotStiff = 9e7;       // [N/m^2]
inline constexpr double kSoftSpotSoft = 4.5e7;      // [N/m^2]
inline constexpr double kSoftSpotStart = 900.0;     // abrupt step down [m]
inline constexpr double kSoftSpotEnd = 1100.0;      // transition starts [m]
inline constexpr double kSoftSpotRampEnd = 1150.0;  // back to stiff [m]

inline Parameters<double> SoftSpotParams() {
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  p.track.s = kSoftSpotStiff;
  p.contact.kH = 5e4;
  return p;
}

inline FeSupport SoftSpotSupport() {
  const Parameters<double> p = SoftSpotParams();
  FeSupport support = ContinuousSupport(p);
  FeSegment soft;
  soft.x_start = kSoftSpotStart;
  soft.x_end = kSoftSpotEnd;
  soft.winkler = {kSoftSpotSoft, p.track.k};
  support.segments.push_back(soft);
  constexpr int kRampSteps = 10;
  const double width = (kSoftSpotRampEnd - kSoftSpotEnd) / kRampSteps;
  for (int i = 0; i < kRampSteps; ++i) {
    FeSegment ramp;
    ramp.x_start = kSoftSpotEnd + i * width;
    ramp.x_end = ramp.x_start + width;
    const double mid = (i + 0.5) / kRampSteps;
    ramp.winkler = {kSoftSpotSoft + (kSoftSpotStiff - kSoftSpotSoft) * mid,
                    p.track.k};
    support.segments.push_back(ramp);
  }
  return support;
}

// The true s at track position x.
inline double SoftSpotTruth(double x) {
  return SoftSpotSupport().WinklerAt(x).s;
}

inline Dataset SoftSpotDataset(double length_m = 2000.0) {
  const Parameters<double> p = SoftSpotParams();
  const IrregularityInput irregularity = LoadIrregularityFile(
      RAILID_SOURCE_DIR "/datasets/irregularity/german_low_rough.json");
  SimulateOptions o;
  o.engine = SimulationEngine::kFe;
  o.fe_support = SoftSpotSupport();
  o.sample_rate = 256.0;
  o.duration = length_m / p.v;
  o.x0 = 0.0;
  o.noise_relative = 0.02;
  o.description =
      "soft spot: s 9e7 -> 4.5e7 N/m^2 at 900-1100 m, ramp back "
      "over 1100-1150 m (FE engine, continuous support)";
  Dataset d = Simulate(p, "soft_spot", irregularity, "", o).dataset;
  d.truth.clear();  // the dataset's scalar truth does not hold s(x)
  return d;
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTING_SOFT_SPOT_DATASET_H_
