// SPDX-License-Identifier: MIT
// Plausibility of datasets: each unit mistake is named, the plausible range
// passes. The static reference is Newton's: the four contact forces carry
// the vehicle's weight g (sum m_i + sum M_j), summed here from the masses.
#include "railid/coupled/plausibility.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "railid/core/error.h"
#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"
#include "testing/test_util.h"

namespace railid {
namespace plausibility_test {

using ::testing::HasSubstr;

const std::string kManchester =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";

double Weight(const Parameters<double>& p) {
  double mass = 0.0;
  for (double m : p.vehicle.m) mass += m;
  for (double m : p.vehicle.M) mass += m;
  return p.g * mass;
}

// Each wheel at a quarter of `factor` times the weight, with a ripple, and a
// sine profile of standard deviation `rms` [m].
Dataset Make(double factor, double rms) {
  Dataset d;
  d.file = "d.json";
  d.params = LoadParametersFile(kManchester);
  d.record.sample_rate = 100.0;
  const double quarter = factor * Weight(d.params) / 4.0;
  for (auto& channel : d.record.contact_force)
    for (int n = 0; n < 200; ++n)
      channel.push_back(quarter * (1.0 + 0.1 * std::sin(0.3 * n)));
  SampledProfile p;
  p.x_start = -50.0;
  p.dx = 0.01;
  for (int j = 0; j < 20000; ++j)  // 200 periods: std = amplitude / sqrt 2
    p.values.push_back(rms * std::sqrt(2.0) * std::sin(2.0 * M_PI * j / 100.0));
  d.irregularity = p;
  return d;
}

std::optional<PlausibilityProblem> ProblemOf(const Dataset& d) {
  const auto f = FindImplausibility(d);
  if (!f) return std::nullopt;
  return f->problem;
}

TEST(Plausibility, MeasuredLevelsPass) {
  for (double factor : {0.25, 0.8, 1.0, 1.3, 4.0})
    for (double rms : {0.0, 1e-7, 1e-5, 2e-3, 0.03})
      EXPECT_EQ(ProblemOf(Make(factor, rms)), std::nullopt)
          << factor << " " << rms;
}

TEST(Plausibility, ForceUnitMistakesAreNamed) {
  EXPECT_EQ(ProblemOf(Make(1e-3, 2e-3)),
            PlausibilityProblem::kForcesInKiloNewtons);
  EXPECT_EQ(ProblemOf(Make(0.6e-3, 2e-3)),
            PlausibilityProblem::kForcesInKiloNewtons);
  EXPECT_EQ(ProblemOf(Make(1e3, 2e-3)),
            PlausibilityProblem::kForcesThousandTooLarge);
  EXPECT_EQ(ProblemOf(Make(-1.0, 2e-3)), PlausibilityProblem::kForcesTensile);
  EXPECT_EQ(ProblemOf(Make(0.02, 2e-3)),
            PlausibilityProblem::kForcesOffStaticLoad);
  const auto f = FindImplausibility(Make(1e-3, 2e-3));
  ASSERT_TRUE(f);
  EXPECT_EQ(f->where, "/record/contact_force");
  EXPECT_EQ(f->likely_unit, "kN");
  EXPECT_THAT(f->message, HasSubstr("forces look like kN"));
  EXPECT_THAT(f->message, HasSubstr("ratio 0.001"));
}

TEST(Plausibility, MissingSamplesAreLeftOutOfTheMean) {
  Dataset d = Make(1e-3, 2e-3);
  d.record.contact_force[0][5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ProblemOf(d), PlausibilityProblem::kForcesInKiloNewtons);
  d = Make(1.0, 2e-3);
  d.record.contact_force[3][7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ProblemOf(d), std::nullopt);
}

TEST(Plausibility, IrregularityUnitMistakesAreNamed) {
  EXPECT_EQ(ProblemOf(Make(1.0, 2.0)),
            PlausibilityProblem::kIrregularityInMillimetres);
  EXPECT_EQ(ProblemOf(Make(1.0, 2000.0)),
            PlausibilityProblem::kIrregularityInMicrometres);
  EXPECT_EQ(ProblemOf(Make(1.0, 2e-11)),
            PlausibilityProblem::kIrregularityThousandTooSmall);
  EXPECT_EQ(ProblemOf(Make(1.0, 1e9)),
            PlausibilityProblem::kIrregularityOutOfRange);
  // An offset (levels above a datum) is not size: the standard deviation is.
  Dataset d = Make(1.0, 2e-3);
  for (double& r : d.irregularity->values) r += 350.0;
  EXPECT_EQ(ProblemOf(d), std::nullopt);
  const InputError e =
      testing::CatchInputError([] { CheckPlausibility(Make(1.0, 2.0)); });
  EXPECT_EQ(e.file(), "d.json");
  EXPECT_EQ(e.where(), "/irregularity/values");
  EXPECT_THAT(e.detail(), HasSubstr("looks like mm"));
  EXPECT_THAT(e.detail(), HasSubstr("standard deviation is 2 m"));
}

// The seven bundled synthetic records (German spectra, broadband; both
// vehicles, ballasted, soft and discretely supported track, 0-5 % noise) at
// their own speed pass; with the parameter set's speed changed, the wheelbase
// notches name the record's speed to 1 %. A short record is not judged.
TEST(Plausibility, SpeedFromTheWheelbaseNotches) {
  int datasets = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           RAILID_SOURCE_DIR "/datasets/synthetic")) {
    SCOPED_TRACE(entry.path().string());
    ++datasets;
    Dataset d = LoadDatasetFile(entry.path().string());
    const double v = d.params.v;
    EXPECT_EQ(ProblemOf(d), std::nullopt);
    d.params.v = 1.05 * v;  // within the tolerance
    EXPECT_EQ(ProblemOf(d), std::nullopt);
    for (double wrong : {3.6 * v, v / 3.6, 0.7 * v, 1.4 * v}) {
      d.params.v = wrong;
      const auto f = FindImplausibility(d);
      ASSERT_TRUE(f) << wrong;
      EXPECT_EQ(f->problem, PlausibilityProblem::kSpeedMismatch);
      EXPECT_EQ(f->where, "/params/v");
      // The implied speed, as printed, within 1 % of the record's.
      const std::size_t at = f->message.find("sit where v = ");
      ASSERT_NE(at, std::string::npos) << f->message;
      EXPECT_NEAR(std::stod(f->message.substr(at + 14)), v, 0.01 * v);
    }
    d.params.v = 3.6 * v;
    EXPECT_THAT(FindImplausibility(d)->message, HasSubstr("km/h given as m/s"));
    PlausibilityLimits off;
    off.check_speed = false;
    EXPECT_EQ(FindImplausibility(d, off), std::nullopt);
    for (auto& channel : d.record.contact_force) channel.resize(2048);
    EXPECT_EQ(ProblemOf(d), std::nullopt);
  }
  EXPECT_EQ(datasets, 7);
}

TEST(Plausibility, LimitsAreValidated) {
  PlausibilityLimits limits;
  limits.force_ratio_min = 6.0;
  EXPECT_THROW(limits.Validate(), InputError);
  limits = PlausibilityLimits{};
  limits.irregularity_rms_min = 0.0;
  EXPECT_THROW(limits.Validate(), InputError);
}

}  // namespace plausibility_test
}  // namespace railid
