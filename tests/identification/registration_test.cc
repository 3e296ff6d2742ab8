// SPDX-License-Identifier: MIT
// Registration and speed (issue 16, item 1) and the verdict (item 6), on the
// bundled records perturbed the way measurements are: the profile offset
// against the record, the speed 1 % off, kN instead of N. References: the
// dataset's truth (made by the exact engine at the true registration),
// central differences of the residual for the new derivatives.
#include "railid/identification/registration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "railid/core/error.h"
#include "railid/identification/fit.h"
#include "railid/identification/line_profile.h"
#include "railid/io/dataset_json.h"
#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace registration_test {

using ::testing::HasSubstr;

// The bundled 2 %-noise record at 60 m/s (2048 Hz), cut to its first
// `seconds`: the profile then reaches far past the record's end, so a
// faster speed or a forward offset stays covered.
Dataset Noisy(double seconds) {
  Dataset d = LoadDatasetFile(
      RAILID_SOURCE_DIR
      "/datasets/synthetic/manchester_ballasted_german_high_60ms_noise2.json");
  const std::size_t n =
      static_cast<std::size_t>(seconds * d.record.sample_rate);
  for (auto& c : d.record.contact_force) c.resize(n);
  return d;
}

double Truth(const Dataset& d, const std::string& name) {
  for (const auto& [truth_name, value] : d.truth)
    if (truth_name == name) return value;
  ADD_FAILURE() << "no truth for " << name;
  return 0.0;
}

double Estimate(const FitSummary& s, const std::string& name) {
  const int m = FindFree(s.free, name);
  EXPECT_GE(m, 0) << name;
  return m < 0 ? 0.0 : s.estimate[m];
}

// The relative rms mismatch between the Jacobian's columns for v and
// dx_irregularity (free = s, v, dx at s = truth, v = 60.0137 m/s, dx =
// 4.37 mm: off the profile's grid, where at dx = 0 and the dataset's v every
// input sample would sit on a grid point) and central differences of step h.
std::array<double, 2> SpeedAndOffsetMismatch(const Dataset& d, double h) {
  const std::vector<FreeParameter> free = MakeFreeParameters(
      {"s", "v", kProfileOffsetName}, {}, d.params, "", "free");
  const RecordResidual residual(d, free, ResidualOptions());
  std::vector<double> u = {free[0].Normalised(d.params.track.s),
                           free[1].Normalised(60.0137),
                           free[2].Normalised(0.00437)};
  const int m = residual.num_residuals(), n = 3;
  std::vector<double> e(m), J(m * n), plus(m), minus(m);
  EXPECT_TRUE(residual.Evaluate(u.data(), e.data(), J.data()));
  std::array<double, 2> mismatch = {1.0, 1.0};
  for (int c = 1; c < n; ++c) {
    std::vector<double> up = u, um = u;
    up[c] += h;
    um[c] -= h;
    EXPECT_TRUE(residual.Evaluate(up.data(), plus.data(), nullptr));
    EXPECT_TRUE(residual.Evaluate(um.data(), minus.data(), nullptr));
    double diff = 0.0, norm = 0.0;
    for (int r = 0; r < m; ++r) {
      const double fd = (plus[r] - minus[r]) / (2.0 * h);
      diff += (fd - J[r * n + c]) * (fd - J[r * n + c]);
      norm += fd * fd;
    }
    EXPECT_GT(norm, 0.0) << free[c].name;
    if (norm > 0.0) mismatch[c - 1] = std::sqrt(diff / norm);
  }
  return mismatch;
}

TEST(Registration, SpeedAndOffsetJacobianMatchesCentralDifferences) {
  Dataset d = Noisy(2.0);
  // A smooth profile on a fine grid over the same span: the Jacobian is
  // -dModel/du whatever the record, and the slope of a linear interpolant
  // jumps at every grid point, where central differences do not converge
  // to the (one-sided) derivative; here the jumps are ~1e-2 of the slope.
  SampledProfile& profile = *d.irregularity;
  const double span = profile.x_end() - profile.x_start;
  profile.dx = 2e-3;
  profile.values.resize(static_cast<std::size_t>(span / profile.dx) + 1);
  for (std::size_t j = 0; j < profile.values.size(); ++j) {
    const double x = profile.x_start + profile.dx * static_cast<double>(j);
    profile.values[j] = 1e-4 * std::sin(2.0 * M_PI * x / 0.7) +
                        3e-4 * std::sin(2.0 * M_PI * x / 3.1 + 1.0) +
                        1e-3 * std::sin(2.0 * M_PI * x / 11.0 + 2.0);
  }
  // Central differences converge to the derivative only once the steps
  // cross few grid points: 1e-8 in u is 2e-7 m of offset.
  for (double mismatch : SpeedAndOffsetMismatch(d, 1e-8))
    EXPECT_LT(mismatch, 1e-4);
}

// Read band-limited (TransformBandLimitedInputs: dr_j/dv = t r'(x), dr_j/ddx
// = -r'(x) by the chirp-z derivative) the profile is smooth, so central
// differences converge on the dataset's own grid.
TEST(Registration, BandLimitedSpeedAndOffsetJacobianMatchesCentralDifferences) {
  Dataset d = Noisy(1.0);
  d.irregularity->interpolation = ProfileInterpolation::kBandLimited;
  for (double mismatch : SpeedAndOffsetMismatch(d, 1e-6))
    EXPECT_LT(mismatch, 1e-6);
}

TEST(Registration, FitRecoversOffsetAndSpeedAndUnbiasedTrack) {
  Dataset d = Noisy(4.0);
  d.record.x0 -= 2.0;  // the profile 2 m behind where the record says
  d.params.v *= 1.01;  // an odometer 1 % fast
  FitOptions o;
  o.free = {"s", "k", "sH", "kH", "v", kProfileOffsetName};
  const FitSummary s = Fit(d, o);
  EXPECT_TRUE(s.registration.ran);
  EXPECT_NEAR(Estimate(s, kProfileOffsetName), -2.0, 0.01);
  EXPECT_NEAR(Estimate(s, "v") / 60.0, 1.0, 1e-4);
  for (const std::string name : {"s", "k", "sH"}) {
    const int m = FindFree(s.free, name);
    EXPECT_LT(std::abs(s.estimate[m] - Truth(d, name)),
              4.0 * s.uncertainty.std_error[m])
        << name << " = " << s.estimate[m];
  }
  EXPECT_EQ(s.assessment.verdict, FitVerdict::kExplained) << s.BriefReport();
}

TEST(Registration, FitThatDoesNotFreeTheOffsetSaysMisregistered) {
  Dataset d = Noisy(4.0);
  d.record.x0 -= 0.05;
  const FitSummary s = Fit(d, FitOptions());
  ASSERT_TRUE(s.quality.registration_checked);
  EXPECT_TRUE(s.quality.registration.significant);
  // At the biased estimate the best shift is near, not at, the truth.
  EXPECT_NEAR(s.quality.registration.offset_m, -0.05, 0.02);
  EXPECT_EQ(s.assessment.verdict, FitVerdict::kNotExplained);
  EXPECT_THAT(s.BriefReport(), HasSubstr("misregistered"));
  EXPECT_THAT(s.BriefReport(), HasSubstr("dx_irregularity"));
}

TEST(Registration, CorrectlyRegisteredRecordPassesTheTest) {
  const FitSummary s = Fit(Noisy(4.0), FitOptions());
  ASSERT_TRUE(s.quality.registration_checked);
  EXPECT_FALSE(s.quality.registration.significant)
      << s.quality.registration.offset_m << " m, "
      << s.quality.registration.speed << " m/s";
  EXPECT_EQ(s.assessment.verdict, FitVerdict::kExplained) << s.BriefReport();
}

TEST(Verdict, NoiseFreeRecordIsExactNotMismatch) {
  Dataset d = LoadDatasetFile(
      RAILID_SOURCE_DIR
      "/datasets/synthetic/manchester_ballasted_german_low_50ms_noise0.json");
  for (auto& c : d.record.contact_force) c.resize(4096);
  const FitSummary s = Fit(d, FitOptions());
  EXPECT_EQ(s.assessment.verdict, FitVerdict::kExact) << s.BriefReport();
  EXPECT_THAT(s.BriefReport(), ::testing::Not(HasSubstr("model mismatch")));
}

TEST(Verdict, RecordInKiloNewtonIsRefusedNotFitted) {
  Dataset d = Noisy(2.0);
  for (auto& c : d.record.contact_force)
    for (double& x : c) x /= 1000.0;
  try {
    Fit(d, FitOptions());
    ADD_FAILURE() << "a record in kN was fitted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/record/contact_force");
    EXPECT_THAT(e.what(), HasSubstr("kN"));
  }
}

TEST(Verdict, RecordOfAnotherVehicleIsNotExplained) {
  Dataset d = Noisy(2.0);
  for (auto& c : d.record.contact_force)
    for (double& x : c) x *= 3.0;  // three times the wheel load
  const FitSummary s = Fit(d, FitOptions());
  EXPECT_EQ(s.assessment.verdict, FitVerdict::kNotExplained);
  EXPECT_THAT(s.BriefReport(), HasSubstr("static wheel load"));
}

TEST(Verdict, StrictFitOfMisregisteredRecordExitsFourWithResultWritten) {
  const testing::TempDir dir("railid_strict");
  Dataset d = Noisy(2.0);
  d.record.x0 -= 0.05;
  const std::string in = dir.Path("shifted.json");
  std::ofstream(in) << DatasetToJson(d).dump();
  const std::string out = dir.Path("fit.json");
  const testing::RunResult r =
      testing::RunIdentify({"fit", in, "--strict", "--out", out});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_THAT(r.err, HasSubstr("not explained"));
  EXPECT_THAT(r.err, HasSubstr("--free s,k,sH,kH,dx_irregularity"));
  std::ifstream result(out);
  EXPECT_TRUE(result.good()) << "the result is written before the exit code";
  const testing::RunResult loose =
      testing::RunIdentify({"fit", in, "--out", out});
  EXPECT_EQ(loose.exit_code, 0) << loose.err;
}

}  // namespace registration_test
}  // namespace railid

namespace railid {
namespace registration_test {

// The bundled noise-free record (50 m/s) cut to `seconds`, its profile
// starting where the rear wheel stands at the first sample: no lead-in.
Dataset WithoutLeadIn(double seconds) {
  Dataset d = LoadDatasetFile(
      RAILID_SOURCE_DIR
      "/datasets/synthetic/manchester_ballasted_german_low_50ms_noise0.json");
  for (auto& c : d.record.contact_force)
    c.resize(static_cast<std::size_t>(seconds * d.record.sample_rate));
  const double rear = d.record.x0 + BuildCoupledModel(d.params).L[3];
  SampledProfile& profile = *d.irregularity;
  const std::size_t j0 = static_cast<std::size_t>(
      std::floor((rear - profile.x_start) / profile.dx));
  profile.values.erase(profile.values.begin(), profile.values.begin() + j0);
  profile.x_start += static_cast<double>(j0) * profile.dx;
  return d;
}

TEST(LeadIn, ProfileStartingAtTheRearWheelFitsAsExactlyAsALongLeadIn) {
  Dataset d = WithoutLeadIn(4.0);
  const std::array<double, 3> truth = {
      d.params.track.s, d.params.track.k, d.params.contact.sH};
  d.params.track.s *= 1.15;  // a start away from the truth
  d.params.track.k *= 0.9;
  d.params.contact.sH *= 1.1;
  const FitSummary s = Fit(d, FitOptions());
  EXPECT_GT(s.skipped_samples, 0);
  EXPECT_GT(s.transient_parameters, 0);
  for (int m = 0; m < 3; ++m) {
    EXPECT_NEAR(s.estimate[m] / truth[m], 1.0, 2e-3) << s.free[m].name;
  }
  EXPECT_NE(s.assessment.verdict, FitVerdict::kNotExplained) << s.BriefReport();
}

TEST(LeadIn, WithoutProjectionTheSameRecordIsReportedNotExplained) {
  Dataset d = WithoutLeadIn(4.0);
  FitOptions o;
  o.residual.transient_projection = false;
  const FitSummary s = Fit(d, o);
  EXPECT_EQ(s.skipped_samples, 0);
  EXPECT_EQ(s.assessment.verdict, FitVerdict::kNotExplained);
  EXPECT_THAT(s.BriefReport(), HasSubstr("start-up transient"));
}

}  // namespace registration_test
}  // namespace railid

namespace railid {
namespace registration_test {

// A misregistered record gives windows that are fitted (status ok) but not
// explained, counted apart; the registered one none.
TEST(Verdict, LineProfileCountsNotExplainedWindowsApart) {
  LineProfileOptions o;
  o.window = 100.0;
  o.step = 100.0;
  o.fallback = false;
  Dataset d = Noisy(3.5);  // 210 m: two windows
  const LineProfileSummary good = FitLineProfile(d, o, 1);
  EXPECT_EQ(good.ok, static_cast<int>(good.windows.size()));
  EXPECT_EQ(good.not_explained, 0);
  d.record.x0 -= 0.05;
  const LineProfileSummary shifted = FitLineProfile(d, o, 1);
  EXPECT_EQ(shifted.ok, static_cast<int>(shifted.windows.size()));
  EXPECT_EQ(shifted.not_explained, shifted.ok);
  for (const WindowResult& w : shifted.windows)
    EXPECT_EQ(w.verdict, FitVerdict::kNotExplained) << w.window.index;
}

}  // namespace registration_test
}  // namespace railid
