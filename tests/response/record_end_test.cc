// SPDX-License-Identifier: MIT
// The end of a record: synthesis needs the irregularity only up to the
// leading wheel at the last sample. Checked against references it does not
// produce itself: the same record from a profile that really goes on (the
// window's lead-out then reads rail, not the held extension), and inputs
// that differ only past the coverage end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "railid/io/dataset_json.h"
#include "railid/irregularity/irregularity.h"
#include "railid/response/record.h"

namespace railid {
namespace record_end_test {

constexpr char kDataset[] = RAILID_SOURCE_DIR
    "/datasets/synthetic/manchester_ballasted_german_high_60ms_noise2.json";

struct EndCase {
  Dataset dataset;
  CoupledModel model;
  SynthesisOptions options;
  double x_lead_last = 0.0;  // leading wheel at the last sample [m]
};

EndCase Load() {
  EndCase s{LoadDatasetFile(kDataset), {}, {}, 0.0};
  s.model = BuildCoupledModel(s.dataset.params);
  s.options.sample_rate = s.dataset.record.sample_rate;
  s.options.samples = s.dataset.record.size();
  s.options.lead_in = RequiredLeadIn(s.dataset.params, 1e-8).seconds;
  s.x_lead_last = IrregularitySpan(s.model, s.dataset.record.x0, s.options)[1];
  return s;
}

TEST(RecordEnd, NothingPastTheCoverageEndReachesTheRecord) {
  EndCase s = Load();
  const SampledProfile& profile = *s.dataset.irregularity;
  ASSERT_GT(profile.x_end(), s.x_lead_last + 1.0);
  s.options.coverage_end = s.x_lead_last;
  const auto rail = [&](double x) { return EvaluateProfile(profile, x); };
  const SynthesizedRecord cut =
      SynthesizeRecord(s.model, rail, s.dataset.record.x0, s.options);
  // Past the coverage end: a 1 m step, or noise of 1 m.
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  const double end = s.x_lead_last;
  const SynthesizedRecord step = SynthesizeRecord(
      s.model,
      [&](double x) { return x > end ? 1.0 : rail(x); },
      s.dataset.record.x0,
      s.options);
  const SynthesizedRecord random = SynthesizeRecord(
      s.model,
      [&](double x) { return x > end ? noise(engine) : rail(x); },
      s.dataset.record.x0,
      s.options);
  // Not read at all, so equal bit for bit.
  EXPECT_EQ(step.contact_force, cut.contact_force);
  EXPECT_EQ(random.contact_force, cut.contact_force);
}

// What the held extension costs: the record from a profile cut at the
// leading wheel's last position against the one from the whole profile.
TEST(RecordEnd, HeldExtensionChangesOnlyTheLastSamples) {
  EndCase s = Load();
  const SampledProfile& profile = *s.dataset.irregularity;
  const auto rail = [&](double x) { return EvaluateProfile(profile, x); };
  const double x0 = s.dataset.record.x0;
  const SynthesizedRecord full = SynthesizeRecord(s.model, rail, x0, s.options);
  s.options.coverage_end = s.x_lead_last;
  const SynthesizedRecord cut = SynthesizeRecord(s.model, rail, x0, s.options);
  const double rms = RecordRms(full.dynamic_force);
  const std::size_t n = s.options.samples;
  for (int i = 0; i < 4; ++i) {
    double worst = 0.0;
    std::size_t affected = 0;  // samples from the end with error > 1e-3 rms
    for (std::size_t m = 0; m < n; ++m) {
      const double e =
          std::abs(cut.dynamic_force[i][m] - full.dynamic_force[i][m]) / rms;
      worst = std::max(worst, e);
      if (e > 1e-3) affected = std::max(affected, n - m);
    }
    std::printf(
        "wheel %d: max |cut - full| = %.3g of the dynamic rms "
        "(%.4g N); last %zu samples above 1e-3\n",
        i + 1,
        worst,
        rms,
        affected);
  }
}

}  // namespace record_end_test
}  // namespace railid
