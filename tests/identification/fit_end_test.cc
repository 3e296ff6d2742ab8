// SPDX-License-Identifier: MIT
// A profile that ends at the leading wheel's last position: the forces are
// causal, so fit and line profile accept it and recover the bundled
// record's truth (generated with the profile going on past the record, so
// the reference does not share the held extension); one metre less is
// refused with the shortfall in metres.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "railid/core/format.h"
#include "railid/identification/fit.h"
#include "railid/identification/line_profile.h"
#include "railid/io/dataset_json.h"
#include "railid/response/record.h"
#include "testing/test_util.h"

namespace railid {
namespace fit_end_test {

using ::testing::HasSubstr;

// The bundled noise-free record (8 s, 2048 Hz, forces stored to 1 mN).
Dataset Bundled() {
  return LoadDatasetFile(
      RAILID_SOURCE_DIR
      "/datasets/synthetic/manchester_ballasted_german_low_50ms_noise0.json");
}

// x0 + v (n - 1) / f_s + L_1.
double LeadingWheelAtLastSample(const Dataset& d) {
  const std::array<double, 4> L = Derive(d.params).L;
  return d.record.x0 + d.params.v * d.record.duration() + L[0];
}

// Keeps the profile up to the first grid point at or past x (within a
// grid step of x), minus `less` metres of whole grid steps.
void CutProfile(double x, double less, Dataset* d) {
  SampledProfile& p = *d->irregularity;
  const auto keep = static_cast<std::size_t>(
      std::ceil((x - p.x_start) / p.dx - 1e-9) + 1 - std::round(less / p.dx));
  ASSERT_LT(keep, p.values.size());
  p.values.resize(keep);
}

// The held extension alters the last few samples of wheels 1 and 2
// (docs/forced-response.md, "The end of the record"): measured, the truth
// comes back to 1e-5 instead of the 1e-6 of the whole profile.
constexpr double kCutProfileTolerance = 1e-4;

FitSummary FitFromFactorTwoOff(Dataset d) {
  d.params.track.s *= 2.0;
  d.params.track.k *= 0.5;
  d.params.contact.sH *= 2.0;
  d.params.contact.kH *= 0.5;
  FitOptions o;
  o.method = FitMethod::kLocal;
  return Fit(d, o);
}

TEST(FitEnd, ProfileEndingAtTheLeadingWheelRecoversTheTruth) {
  const Dataset whole = Bundled();
  Dataset d = whole;
  const double x_lead = LeadingWheelAtLastSample(d);
  CutProfile(x_lead, 0.0, &d);
  ASSERT_GE(d.irregularity->x_end(), x_lead);
  ASSERT_LT(d.irregularity->x_end(), x_lead + d.irregularity->dx);
  const FitSummary cut = FitFromFactorTwoOff(d);
  const FitSummary full = FitFromFactorTwoOff(whole);
  ASSERT_EQ(cut.estimate.size(), d.truth.size());
  // Said, not hidden; the whole profile reaches through the lead-out.
  // (Both carry model-check notes: the residual of a noise-free record is
  // the 1 mN rounding of the stored forces, far from white noise.)
  const auto says_held = [](const FitSummary& r) {
    for (const std::string& note : r.notes)
      if (note.find("holds r") != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(says_held(cut));
  EXPECT_FALSE(says_held(full));
  for (std::size_t m = 0; m < d.truth.size(); ++m) {
    const double error = cut.estimate[m] / d.truth[m].second - 1.0;
    const double reference = full.estimate[m] / d.truth[m].second - 1.0;
    std::printf("%s: relative error %.3g (whole profile %.3g)\n",
                d.truth[m].first.c_str(),
                error,
                reference);
    RecordProperty(d.truth[m].first, std::to_string(error));
    EXPECT_NEAR(error, 0.0, kCutProfileTolerance) << d.truth[m].first;
    EXPECT_NEAR(reference, 0.0, 1e-6) << d.truth[m].first;
  }
}

TEST(FitEnd, OneMetreLessIsRefusedWithTheShortfall) {
  Dataset d = Bundled();
  const double x_lead = LeadingWheelAtLastSample(d);
  CutProfile(x_lead, 1.0, &d);
  const double short_end = x_lead - d.irregularity->x_end();
  ASSERT_NEAR(short_end, 1.0, d.irregularity->dx);
  const InputError e = testing::CatchInputError([&] { Fit(d, {}); });
  EXPECT_EQ(e.where(), "/irregularity");
  EXPECT_THAT(e.detail(),
              HasSubstr(FormatNumber(short_end) + " m short at the end"));
}

TEST(FitEnd, LineProfileFitsTheLastWindow) {
  // Two 200 m windows over the 400 m record: the second ends at its last
  // sample, where the profile ends too.
  Dataset d = Bundled();
  CutProfile(LeadingWheelAtLastSample(d), 0.0, &d);
  LineProfileOptions o;
  o.window = 200.0;
  o.step = 200.0;
  o.fit.free = {"s", "k"};
  const LineProfileSummary s = FitLineProfile(d, o, 1);
  ASSERT_EQ(s.windows.size(), 2u);
  EXPECT_EQ(
      s.windows.back().window.first_sample + s.windows.back().window.samples,
      d.record.size());
  for (const WindowResult& w : s.windows) {
    EXPECT_EQ(w.status, WindowStatus::kOk) << w.reason;
    EXPECT_NEAR(w.estimate[0] / 9.4e7, 1.0, 1e-3);
  }
}

}  // namespace fit_end_test
}  // namespace railid
