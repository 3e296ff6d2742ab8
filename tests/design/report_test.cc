// SPDX-License-Identifier: MIT
// What `identify tune` prints (TuneSummary::BriefReport, CandidateReport):
// variables at a bound flagged, each objective term with its unit and
// contribution, each constraint's margin with its unit and the relative
// violation explained.
#include "railid/design/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "design/study_fixtures.h"
#include "railid/design/tune.h"

namespace railid {
namespace report_test {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(AtBound, WithinATenthOfAPercentOfTheSearchInterval) {
  const Study study = testing::SecondaryDampingStudy();
  const DesignVariable& k = study.variables[0];  // log, 5e4..1.5e6
  const DesignVariable& s = study.variables[1];  // linear, 1.5e6..4e6
  EXPECT_EQ(AtBound(s, 1.5e6), BoundSide::kLower);
  EXPECT_EQ(AtBound(s, 1.5e6 + 2e3), BoundSide::kLower);  // 0.08 % of 2.5e6
  EXPECT_EQ(AtBound(s, 1.5e6 + 3e3), BoundSide::kInside);
  EXPECT_EQ(AtBound(s, 4e6), BoundSide::kUpper);
  // Log scale: 0.1 % of ln(30) above 5e4 is a factor exp(0.0034).
  EXPECT_EQ(AtBound(k, 5e4 * 1.003), BoundSide::kLower);
  EXPECT_EQ(AtBound(k, 5e4 * 1.004), BoundSide::kInside);
  EXPECT_EQ(AtBound(k, 2.3e5), BoundSide::kInside);
}

TEST(TuneBriefReport, FlagsAVariableAtItsBound) {
  const Study study = testing::SecondaryDampingStudy();
  TuneSummary t;
  t.start = {1e5, 2e6};
  t.optimum = {2.3e5, 1.5e6};  // the softest secondary stiffness
  t.evaluations = 10;
  const std::string report = t.BriefReport(study);
  EXPECT_THAT(report,
              HasSubstr("secondary_s      2e+06 -> 1.5e+06 N/m  AT ITS LOWER "
                        "BOUND 1.5e+06 N/m"));
  EXPECT_THAT(report, Not(HasSubstr("N s/m  AT ITS")));
}

TEST(CandidateReport, TermsWithUnitsAndConstraintMargins) {
  Study study = testing::SecondaryDampingStudy();
  DesignConstraint bounce;
  bounce.quantity.kind = QuantityKind::kModalFrequency;
  bounce.quantity.mode_name = "carbody_bounce";
  bounce.min = 0.7;
  bounce.max = 1.4;
  study.constraints = {bounce};
  CandidateEvaluation e;
  e.ok = true;
  e.feasible = true;
  e.objective = 0.25;
  e.terms.resize(1);
  e.terms[0].name = "min_damping_ratio";
  e.terms[0].value = 0.25;
  e.constraints.resize(1);
  e.constraints[0].name = "carbody_bounce_hz";
  e.constraints[0].value = 1.0679;
  // (q - max) / |max| = -0.2372, (min - q) / |min| = -0.5256: the larger.
  e.violation = {(1.0679 - 1.4) / 1.4};
  const std::string report = CandidateReport("after ", study, e);
  EXPECT_THAT(report, HasSubstr("objective 0.25 (maximised), feasible"));
  EXPECT_THAT(report, HasSubstr("term min_damping_ratio"));
  EXPECT_THAT(report, HasSubstr("0.25 - x weight 1 = 0.25"));
  EXPECT_THAT(report,
              HasSubstr("constraint 0.7 <= carbody_bounce_hz <= 1.4 Hz: "
                        "1.0679 Hz, margin +0.3321 Hz, satisfied (relative "
                        "violation -0.237 = -margin / |bound|"));
}

TEST(ConstraintMargin, IsMinusTheViolationTimesTheActiveBound) {
  DesignConstraint c;
  c.min = 0.7;
  c.max = 1.4;
  EXPECT_NEAR(ConstraintMargin(c, 1.0679), 0.3321, 1e-12);
  EXPECT_NEAR(ConstraintMargin(c, 0.8), 0.1, 1e-12);
  EXPECT_NEAR(ConstraintMargin(c, 1.5), -0.1, 1e-12);
  DesignConstraint only_max;
  only_max.max = 0.25;
  EXPECT_NEAR(ConstraintMargin(only_max, 0.182512), 0.067488, 1e-12);
  DesignConstraint only_min;
  only_min.min = 0.05;
  EXPECT_NEAR(ConstraintMargin(only_min, 0.03), -0.02, 1e-12);
}

}  // namespace report_test
}  // namespace railid
