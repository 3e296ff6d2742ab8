// SPDX-License-Identifier: MIT
// Records from a sampled profile read band-limited (RecordWindow's
// SampledProfile constructor) against a second synthesis path: the record
// of the closed-form function the samples came from. The linear reading of
// the same samples is off by the sinc^2 attenuation (printed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "railid/io/params_json.h"
#include "railid/irregularity/band_limited_profile.h"
#include "railid/response/record.h"
#include "testing/harmonic_profile.h"

namespace railid {
namespace band_limited_record_test {

double RmsDifference(const SynthesizedRecord& a, const SynthesizedRecord& b) {
  std::array<std::vector<double>, 4> d = a.dynamic_force;
  for (int i = 0; i < 4; ++i)
    for (std::size_t m = 0; m < d[i].size(); ++m)
      d[i][m] -= b.dynamic_force[i][m];
  return RecordRms(d);
}

TEST(BandLimitedRecord, MatchesTheRecordOfTheClosedFormProfile) {
  const Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  const CoupledModel model = BuildCoupledModel(p);
  SynthesisOptions o;
  o.sample_rate = 2048.0;
  o.samples = 2048;
  o.lead_in = 3.0;  // the same in both paths: no need to decay fully
  const double dx = p.v / (o.oversampling * o.sample_rate);
  const testing::HarmonicProfile analytic(dx);
  // The profile reaches a margin of the band-limited kernel (and a metre)
  // past what the window reads, so that its ends do not show.
  const double x0 = 100.0;
  const double margin = BandLimitedMargin(kProfilePassFraction) * dx + 1.0;
  const double lo = IrregularitySpan(model, x0, o)[0] - margin;
  const double hi = x0 +
                    p.v * ((o.samples - 1) / o.sample_rate +
                           SynthesisLeadOut(o.sample_rate, o.oversampling)) +
                    model.L[0] + margin;
  const auto n = static_cast<std::size_t>((hi - lo) / dx) + 1;
  const SampledProfile band =
      analytic.Sample(lo, dx, n, ProfileInterpolation::kBandLimited);
  SampledProfile linear = band;
  linear.interpolation = ProfileInterpolation::kLinear;

  const SynthesizedRecord exact = SynthesizeRecord(model, analytic, x0, o);
  o.coverage_end = band.x_end();
  const SynthesizedRecord from_band = SynthesizeRecord(model, band, x0, o);
  const SynthesizedRecord from_linear = SynthesizeRecord(model, linear, x0, o);
  const double rms = RecordRms(exact.dynamic_force);
  const double band_error = RmsDifference(from_band, exact) / rms;
  const double linear_error = RmsDifference(from_linear, exact) / rms;
  std::printf(
      "dynamic rms %.4g N; band-limited off by %.3g, linear by %.3g "
      "of it\n",
      rms,
      band_error,
      linear_error);
  ASSERT_GT(rms, 100.0);
  EXPECT_LT(band_error, 1e-4);
  EXPECT_GT(linear_error, 1e-2);  // the attenuation the field is for
}

}  // namespace band_limited_record_test
}  // namespace railid
