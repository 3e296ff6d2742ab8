// SPDX-License-Identifier: MIT
// identify tune's search against brute force (test 1 of the design issue)
// and its constraint handling (test 2; the `identify modes` recompute is in
// tests/cli/design_commands_test.cc).
#include "railid/design/tune.h"

#include <gtest/gtest.h>

#include <cmath>

#include "design/study_fixtures.h"
#include "railid/design/sweep.h"

namespace railid {
namespace tune_test {

TEST(Tune, TwoVariablesAtLeastAsGoodAsA50x50GridAndWithinOneCell) {
  const Study study = testing::SecondaryDampingStudy();
  // Brute force: the same objective on a 50 x 50 grid.
  constexpr int kGrid = 50;
  SweepOptions grid;
  grid.axes = {{"secondary_k", kGrid}, {"secondary_s", kGrid}};
  grid.threads = 2;
  const SweepSummary brute = Sweep(study, grid);
  ASSERT_GE(brute.best_index, 0);
  const CandidateEvaluation& best = brute.points[brute.best_index];
  ASSERT_TRUE(best.ok) << best.message;
  const TuneSummary s = Tune(study);
  ASSERT_TRUE(s.after.ok) << s.after.message;
  EXPECT_FALSE(s.stopped_by_error) << s.Termination();
  // Round-off of the spectrum (Newton to ~1e-13 relative) only.
  constexpr double kObjectiveRoundoff = 1e-9;
  EXPECT_GE(s.after.objective, best.objective - kObjectiveRoundoff)
      << "tuned " << s.after.objective << ", grid " << best.objective;
  // One grid cell in the unit coordinates of each variable.
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    const double cell = 1.0 / (kGrid - 1);
    EXPECT_LE(std::abs(ToUnit(study.variables[i], s.optimum[i]) -
                       ToUnit(study.variables[i], best.x[i])),
              cell)
        << study.variables[i].name << ": tuned " << s.optimum[i]
        << ", grid best " << best.x[i];
  }
  EXPECT_EQ(s.history.size(), static_cast<std::size_t>(s.evaluations));
}

TEST(Tune, ConstrainedOptimumSatisfiesEveryConstraint) {
  Study study = testing::SecondaryDampingStudy();
  // The carbody bounce frequency must stay in 1.45..1.8 Hz, which excludes
  // the softest secondary springs the unconstrained optimum prefers.
  QuantitySpec bounce;
  bounce.kind = QuantityKind::kModalFrequency;
  bounce.mode_name = "carbody_bounce";
  bounce.name = "carbody_bounce_hz";
  bounce.band_hz = {0.0, 3.0};
  study.constraints = {{bounce, 1.45, 1.8}};
  study.algorithm.name = "GN_ISRES";
  study.algorithm.max_evaluations = 400;
  study.algorithm.refine = "LN_COBYLA";
  study.algorithm.refine_evaluations = 100;
  const TuneSummary s = Tune(study);
  ASSERT_TRUE(s.after.feasible) << s.Termination();
  const double f = s.after.constraints[0].value;
  EXPECT_GE(f, 1.45);
  EXPECT_LE(f, 1.8);
  // Independent check of the constraint: the spectrum of the returned
  // params, computed afresh.
  Parameters<double> p = s.params;
  p.v = 50.0;
  SpectrumOptions o;
  o.fmax_hz = 3.0;
  const Spectrum spectrum = ComputeSpectrum(p, o);
  ASSERT_TRUE(spectrum.certified);
  double fresh = NAN;
  for (const CoupledMode& m : spectrum.modes) {
    if (m.name == "carbody_bounce" && std::isnan(fresh)) fresh = m.frequency_hz;
  }
  EXPECT_DOUBLE_EQ(fresh, f);
  // Every variable inside its bounds, tied parameters equal.
  EXPECT_EQ(s.params.vehicle.k[4], s.params.vehicle.k[5]);
  EXPECT_EQ(s.params.vehicle.s[4], s.params.vehicle.s[5]);
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    EXPECT_GE(s.optimum[i], study.variables[i].bounds[0]);
    EXPECT_LE(s.optimum[i], study.variables[i].bounds[1]);
  }
}

TEST(Tune, AnEvaluationErrorStopsTheSearchCleanlyWithItsReason) {
  // A foundation stiffness s < 0 cannot come from a study file (the loader
  // checks every corner of the bounds); built in code, it makes the model's
  // internal check throw inside the objective.
  Study study = testing::SecondaryDampingStudy();
  DesignVariable s;
  s.name = "foundation";
  s.parameters = {ParameterIndex("s")};
  s.bounds = {-2e8, -1e8};
  s.start = -1.5e8;
  s.unit = "N/m^2";
  study.variables = {s};
  TuneSummary summary;
  ASSERT_NO_THROW(summary = Tune(study));
  EXPECT_TRUE(summary.stopped_by_error);
  EXPECT_NE(summary.Termination().find("FORCED_STOP"), std::string::npos)
      << summary.Termination();
  EXPECT_EQ(summary.evaluations, 0);  // the failed one is not a result
  EXPECT_FALSE(summary.after.ok);
  EXPECT_FALSE(summary.after.message.empty());
}

TEST(Tune, TerminationTextFromTheStages) {
  // railid-tune/1 "termination" and the stderr summary spell the stages so.
  TuneSummary s;
  s.stages = {{"GN_ISRES", TuneTermination::kMaxevalReached, 0, ""},
              {"LN_COBYLA", TuneTermination::kForcedStop, 0, "bad k1"}};
  EXPECT_EQ(s.Termination(),
            "GN_ISRES: MAXEVAL_REACHED; LN_COBYLA: FORCED_STOP: bad k1");
  EXPECT_EQ(
      ToString(TuneStage{"GN_ISRES", TuneTermination::kOtherResult, 7, ""}),
      "GN_ISRES: NLOPT_RESULT_7");
  EXPECT_EQ(ToString(TuneStage{"LN_BOBYQA", TuneTermination::kFailure, 0, "x"}),
            "LN_BOBYQA: FAILURE: x");
  EXPECT_EQ(ToString(TuneTermination::kRoundoffLimited), "ROUNDOFF_LIMITED");
}

}  // namespace tune_test
}  // namespace railid
