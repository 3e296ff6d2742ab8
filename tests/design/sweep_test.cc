// SPDX-License-Identifier: MIT
// identify sweep's grid: -j 1 and -j 2 give identical results in the same
// order (test 5), and each point equals a direct evaluation.
#include "railid/design/sweep.h"

#include <gtest/gtest.h>

#include "design/study_fixtures.h"
#include "railid/core/error.h"
#include "railid/design/tune.h"
#include "railid/io/design_json.h"

namespace railid {
namespace sweep_test {

TEST(Sweep, OneAndTwoThreadsGiveIdenticalResults) {
  const Study study = testing::SecondaryDampingStudy();
  SweepOptions o;
  o.axes = {{"secondary_k", 5}, {"secondary_s", 4}};
  o.threads = 1;
  const SweepSummary serial = Sweep(study, o);
  o.threads = 2;
  const SweepSummary parallel = Sweep(study, o);
  ASSERT_EQ(serial.points.size(), 20u);
  ASSERT_EQ(parallel.points.size(), 20u);
  EXPECT_EQ(SweepSummaryToJson(study, serial).dump(),
            SweepSummaryToJson(study, parallel).dump());
  // Grid order: row-major, last axis fastest; values from the bounds.
  EXPECT_EQ(serial.points[1].x[1], FromUnit(study.variables[1], 1.0 / 3.0));
  EXPECT_EQ(serial.points[4].x[0], FromUnit(study.variables[0], 0.25));
  EXPECT_EQ(serial.points[19].x, (std::vector<double>{1.5e6, 4e6}));
  // A point equals the candidate evaluated on its own.
  const CandidateEvaluation direct =
      EvaluateCandidate(study, serial.points[7].x);
  EXPECT_EQ(direct.objective, serial.points[7].objective);
}

TEST(Sweep, RejectsBadAxes) {
  const Study study = testing::SecondaryDampingStudy();
  SweepOptions o;
  o.axes = {{"secondary_q", 5}};
  EXPECT_THROW(Sweep(study, o), InputError);
  o.axes = {{"secondary_k", 1}};
  EXPECT_THROW(Sweep(study, o), InputError);
  o.axes = {{"secondary_k", 3}, {"secondary_k", 3}};
  EXPECT_THROW(Sweep(study, o), InputError);
}

TEST(Sweep, NamesTheOptionsFieldNotTheFlag) {
  // identify sweep maps "threads" and "axes" to its flags (option_names.h).
  SweepOptions o;
  o.threads = 0;
  try {
    o.Validate();
    ADD_FAILURE() << "threads = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "threads");
    EXPECT_EQ(e.detail(), "0: expected 1..256 threads");
  }
  o.threads = 1;
  o.axes = {{"secondary_k", 1}};
  try {
    Sweep(testing::SecondaryDampingStudy(), o);
    ADD_FAILURE() << "one point accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "axes");
    EXPECT_EQ(e.detail(), "secondary_k=1: expected 2..10000 points");
  }
}

TEST(Sweep, BriefReportNamesTheBestPoint) {
  const Study study = testing::SecondaryDampingStudy();
  SweepSummary s;
  s.points.resize(3);
  s.points[2].x = {40000, 2e6};
  s.points[2].objective = 0.125;
  s.failed_points = 1;
  s.best_index = 2;
  s.threads = 2;
  s.time_s = 1.234;
  EXPECT_EQ(s.BriefReport(study),
            study.file +
                ": 3 points (1 not usable) in 1.23 s on 2 threads\n"
                "  best grid point: " +
                study.variables[0].name + " = 40000 " +
                study.variables[1].name +
                " = 2e+06; objective 0.125 (NOT "
                "feasible)\n");
}

}  // namespace sweep_test
}  // namespace railid
