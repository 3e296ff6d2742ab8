// SPDX-License-Identifier: MIT
// Identification acceptance on synthetic records of the exact engine:
// recovery from far starting points (local) and from bounds only (global),
// calibrated errors with noise, a wrong local minimum that the global search
// avoids, identifiability and bad input.
#include "railid/identification/fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "railid/io/dataset_json.h"
#include "railid/io/fit_json.h"
#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"
#include "testing/cli_runner.h"
#include "testing/synthetic_dataset.h"
#include "testing/test_util.h"

namespace railid {
namespace fit_test {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kRecoveryTolerance = 1e-6;  // relative (issue, item 1)

Parameters<double> Truth() { return testing::SyntheticTruth(); }

Dataset Synthetic(double duration, double noise_relative, uint64_t seed) {
  return testing::SyntheticDataset(duration, noise_relative, seed);
}

std::array<double, 4> TruthValues() {
  const Parameters<double> p = Truth();
  return {p.track.s, p.track.k, p.contact.sH, p.contact.kH};
}

void ExpectRecovered(const FitSummary& r, double tolerance) {
  const std::array<double, 4> truth = TruthValues();
  for (int m = 0; m < 4; ++m) {
    EXPECT_NEAR(r.estimate[m] / truth[m], 1.0, tolerance)
        << r.free[m].name << ": " << r.local.termination.ToString();
    EXPECT_TRUE(r.uncertainty.identifiable[m]) << r.free[m].name;
  }
}

// The bundled noise-free record (8 s, 2048 Hz, forces stored to 1 mN).
Dataset Bundled() {
  return LoadDatasetFile(
      RAILID_SOURCE_DIR
      "/datasets/synthetic/manchester_ballasted_german_low_50ms_noise0.json");
}

TEST(Fit, LocalRecoversEveryParameterFromFactorTwoOff) {
  Dataset d = Bundled();
  d.params.track.s *= 2.0;
  d.params.track.k *= 0.5;
  d.params.contact.sH *= 2.0;
  d.params.contact.kH *= 0.5;
  FitOptions o;
  o.method = FitMethod::kLocal;
  const FitSummary r = Fit(d, o);
  ExpectRecovered(r, kRecoveryTolerance);
  for (double nrmse : r.quality.nrmse_time) EXPECT_LT(nrmse, 1e-5);
}

TEST(Fit, GlobalRecoversEveryParameterFromBoundsOnly) {
  // Start at the corner of the box; the global search sees only the bounds.
  Dataset d = Bundled();
  const std::array<double, 4> truth = TruthValues();
  const char* names[] = {"s", "k", "sH", "kH"};
  FitOptions o;
  o.method = FitMethod::kGlobal;
  o.global_evaluations = 150;
  for (int m = 0; m < 4; ++m)
    o.bounds.push_back({names[m], {truth[m] / 4.0, truth[m] * 4.0}});
  d.params.track.s = truth[0] / 4.0;
  d.params.track.k = truth[1] * 4.0;
  d.params.contact.sH = truth[2] / 4.0;
  d.params.contact.kH = truth[3] * 4.0;
  const FitSummary r = Fit(d, o);
  EXPECT_EQ(ToString(r.global.algorithm), std::string("direct_l"));
  EXPECT_TRUE(r.global.ran);
  EXPECT_GT(r.global.evaluations, 0);
  ExpectRecovered(r, kRecoveryTolerance);
}

TEST(Fit, NoisyEstimatesLieWithinThreeStandardErrors) {
  // The bundled 5 % noise record (soft track, 40 m/s, 8 s).
  const Dataset d = LoadDatasetFile(
      RAILID_SOURCE_DIR
      "/datasets/synthetic/manchester_soft_german_low_40ms_noise5.json");
  FitOptions o;
  o.method = FitMethod::kLocal;
  const FitSummary r = Fit(d, o);
  for (std::size_t m = 0; m < r.free.size(); ++m) {
    double truth = 0.0;
    for (const auto& [name, value] : d.truth)
      if (name == r.free[m].name) truth = value;
    ASSERT_TRUE(r.uncertainty.identifiable[m]) << r.free[m].name;
    EXPECT_LT(std::abs(r.estimate[m] - truth),
              3.0 * r.uncertainty.std_error[m])
        << r.free[m].name << " " << r.estimate[m] << " +- "
        << r.uncertainty.std_error[m];
    EXPECT_LT(r.uncertainty.ci95[m][0], r.estimate[m]);
    EXPECT_GT(r.uncertainty.ci95[m][1], r.estimate[m]);
  }
  // The record was made by the model being fitted: its residual is the
  // noise, and the result says so.
  EXPECT_FALSE(r.quality.model_check.mismatch)
      << ToString(r.quality.model_check.verdict);
  const auto json = FitSummaryToJson(r, d);
  EXPECT_EQ(json["model_check"]["verdict"], "consistent with noise");
  EXPECT_EQ(json["model_check"]["wheel_correlation"]["pairs"].size(), 6u);
}

TEST(Fit, ContactDampingIsNotIdentifiableBelow100Hz) {
  // k_H acts through the contact spring's P1 resonance (500-1000 Hz): a
  // record band-limited to 100 Hz cannot inform it.
  const Dataset d = Synthetic(1.0, 0.02, 3);
  FitOptions o;
  o.method = FitMethod::kLocal;
  o.band_hz = std::array<double, 2>{2.0, 100.0};
  const FitSummary r = Fit(d, o);
  ASSERT_EQ(r.free[3].name, "kH");
  EXPECT_FALSE(r.uncertainty.identifiable[3])
      << r.uncertainty.identifiability_notes[3];
  EXPECT_FALSE(r.uncertainty.identifiability_notes[3].empty());
  EXPECT_TRUE(r.uncertainty.identifiable[0]) << "s is informed by the P2 band";
}

// Acceptance item 3 (docs/identification.md, "Validation"): from s x 10,
// sH / 10 the local method (band-power stage, then the record residual)
// converges to the rigid-track minimum, where the wheelset on a soft contact
// spring, f = sqrt((sH + s1) / m1) / 2 pi (rigid rail: single-degree-of-
// freedom oscillator; the bogie, at 7 Hz, is an inertial base at 44 Hz),
// stands in for the true wheelset-on-track P2 modes; the global search finds
// the truth. First 2 s of the bundled noise-free record (the synthesis is
// exact per sample, so a shorter record is the same measurement).
constexpr int kTwoSeconds = 4096;  // samples at 2048 Hz
// The wrong minimum lies far out: s more than this factor above the truth.
constexpr double kWrongStiffnessFactor = 100.0;
// Its cost exceeds the truth's by far more than round-off (the noise-free
// record is stored to 1 mN: truth cost ~1e-2 N^2; the wrong one misses the
// P1 band entirely, ~1e11 N^2).
constexpr double kWrongCostRatio = 1e6;
// Certified wheelset-on-track (P2) modes of this vehicle and track:
// 43.74 and 45.32 Hz (docs/model.md, spectrum of the coupled system).
constexpr double kP2LowHz = 43.74;
constexpr double kP2HighHz = 45.32;
// The rigid-rail oscillator ignores the rail's residual compliance and the
// bogie's motion: allow this relative margin around the P2 pair.
constexpr double kP2Margin = 0.05;

TEST(Fit, LocalFallsIntoTheRigidTrackMinimumGlobalFindsTheTruth) {
  Dataset d = Bundled();
  for (std::vector<double>& channel : d.record.contact_force)
    channel.resize(kTwoSeconds);
  const std::array<double, 4> truth = TruthValues();
  d.params.track.s = 10.0 * truth[0];
  d.params.contact.sH = truth[2] / 10.0;
  FitOptions o;
  o.method = FitMethod::kLocal;
  const FitSummary local = Fit(d, o);
  ASSERT_EQ(local.free[0].name, "s");
  EXPECT_EQ(local.local.termination.kind, TerminationKind::kConverged);
  EXPECT_THAT(local.local.termination.ToString(), StartsWith("CONVERGENCE"));
  EXPECT_GT(local.estimate[0], kWrongStiffnessFactor * truth[0]);
  const Parameters<double> p = Truth();
  const double f_wheelset =
      std::sqrt((local.estimate[2] + p.vehicle.s[0]) / p.vehicle.m[0]) /
      (2.0 * M_PI);
  EXPECT_GT(f_wheelset, (1.0 - kP2Margin) * kP2LowHz);
  EXPECT_LT(f_wheelset, (1.0 + kP2Margin) * kP2HighHz);

  o.method = FitMethod::kGlobal;  // the built-in box, as --bounds in docs
  o.bounds = {{"s", {1e6, 1e10}},
              {"k", {1e2, 1e7}},
              {"sH", {1e8, 1e11}},
              {"kH", {0.0, 1e6}}};
  const FitSummary global = Fit(d, o);
  ExpectRecovered(global, kRecoveryTolerance);
  EXPECT_GT(local.local.cost, kWrongCostRatio * global.local.cost);
}

TEST(FitCommand, BadDatasetsExitTwoWithoutOutput) {
  const testing::TempDir dir("railid_fit");
  Dataset d = Synthetic(0.5, 0.0, 1);
  const std::string good = dir.File("good.json", DatasetToJson(d).dump());
  d.irregularity.reset();
  const std::string bare = dir.File("bare.json", DatasetToJson(d).dump());
  const std::string out = dir.Path("out.json");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"fit", bare, "--out", out}, "/irregularity"},
      {{"fit", good, "--free", "s,frob", "--out", out}, "--free"},
      {{"fit", good, "--band", "5,5", "--out", out}, "--band"},
      {{"fit", good, "--method", "best", "--out", out}, "--method"},
      {{"fit", good, "--bounds", "s=1e9", "--out", out}, "--bounds"},
      {{"fit", dir.Path("missing.json"), "--out", out}, "missing.json"}};
  for (const auto& [args, expected] : cases) {
    const testing::RunResult r = testing::RunIdentify(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(expected));
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(Fit, BadFreeNamesAndBandsAreInputErrors) {
  const Dataset d = Synthetic(0.5, 0.0, 1);
  FitOptions o;
  o.free = {"s", "sh"};
  const InputError typo = testing::CatchInputError([&] { Fit(d, o); });
  EXPECT_EQ(typo.where(), "free");  // the field; the CLI names --free
  EXPECT_THAT(typo.detail(), HasSubstr("did you mean sH"));
  o.free = {"l1"};
  EXPECT_THAT(testing::CatchInputError([&] { Fit(d, o); }).detail(),
              HasSubstr("geometry"));
  o.free = {"s"};
  o.band_hz = std::array<double, 2>{900.0, 1000.0};  // above the exact band
  EXPECT_THAT(testing::CatchInputError([&] { Fit(d, o); }).detail(),
              HasSubstr("holds no frequency"));
  o.band_hz.reset();
  o.bounds = {{"s", {2e8, 1e9}}};  // initial value below the bounds
  EXPECT_THAT(testing::CatchInputError([&] { Fit(d, o); }).detail(),
              HasSubstr("outside its bounds"));
}

}  // namespace fit_test
}  // namespace railid
