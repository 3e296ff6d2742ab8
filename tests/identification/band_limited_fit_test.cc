// SPDX-License-Identifier: MIT
// The fit honours the profile's declared interpolation: a noise-free record
// simulated from a closed-form band-limited profile, stored as its samples
// with "bandlimited", is fitted back to the truth from 10 % off; the same
// samples declared "linear" give the record a sinc^2-attenuated input and
// the fit a bias (both printed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "railid/identification/fit.h"
#include "railid/io/params_json.h"
#include "railid/irregularity/band_limited_profile.h"
#include "railid/response/record.h"
#include "testing/harmonic_profile.h"

namespace railid {
namespace band_limited_fit_test {

Dataset BandLimitedDataset() {
  Dataset d;
  d.params = LoadParametersFile(RAILID_SOURCE_DIR
                                "/datasets/params/manchester_ballasted.json");
  d.params.contact.kH = 5e4;
  const CoupledModel model = BuildCoupledModel(d.params);
  const double v = d.params.v;
  SynthesisOptions o;
  o.sample_rate = 2048.0;
  o.samples = 2048;
  o.lead_in = RequiredLeadIn(d.params).seconds;
  const double dx = v / (o.oversampling * o.sample_rate);
  const testing::HarmonicProfile analytic(dx);
  // The fit's lead-in is up to twice the required one: the profile starts
  // before that, a kernel margin earlier, and reaches through the lead-out.
  const double margin = BandLimitedMargin(kProfilePassFraction) * dx + 1.0;
  const double x0 = 0.0;
  const double lo = x0 + model.L[3] - 2.0 * v * o.lead_in - margin;
  const double hi = x0 +
                    v * ((o.samples - 1) / o.sample_rate +
                         SynthesisLeadOut(o.sample_rate, o.oversampling)) +
                    model.L[0] + margin;
  const SynthesizedRecord rec = SynthesizeRecord(model, analytic, x0, o);
  d.record.sample_rate = o.sample_rate;
  d.record.x0 = x0;
  d.record.contact_force = rec.contact_force;
  d.irregularity = analytic.Sample(lo,
                                   dx,
                                   static_cast<std::size_t>((hi - lo) / dx) + 1,
                                   ProfileInterpolation::kBandLimited);
  d.truth = {{"s", d.params.track.s},
             {"k", d.params.track.k},
             {"sH", d.params.contact.sH}};
  return d;
}

std::vector<double> RelativeErrors(Dataset d) {
  d.params.track.s *= 1.1;
  d.params.track.k *= 0.9;
  d.params.contact.sH *= 1.1;
  FitOptions o;
  o.method = FitMethod::kLocal;
  o.free = {"s", "k", "sH"};
  const FitSummary fit = Fit(d, o);
  std::vector<double> errors;
  for (std::size_t m = 0; m < d.truth.size(); ++m)
    errors.push_back(fit.estimate[m] / d.truth[m].second - 1.0);
  return errors;
}

TEST(BandLimitedFit, RecoversTheTruthOnlyWhenReadBandLimited) {
  Dataset d = BandLimitedDataset();
  const std::vector<double> band = RelativeErrors(d);
  d.irregularity->interpolation = ProfileInterpolation::kLinear;
  const std::vector<double> linear = RelativeErrors(d);
  double worst_linear = 0.0;
  for (std::size_t m = 0; m < band.size(); ++m) {
    std::printf("%s: band-limited %.3g, linear %.3g\n",
                d.truth[m].first.c_str(),
                band[m],
                linear[m]);
    EXPECT_LT(std::abs(band[m]), 1e-3) << d.truth[m].first;
    worst_linear = std::max(worst_linear, std::abs(linear[m]));
  }
  EXPECT_GT(worst_linear, 2e-3);
}

}  // namespace band_limited_fit_test
}  // namespace railid
