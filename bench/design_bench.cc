// SPDX-License-Identifier: MIT
// Design studies (issue goal: one objective evaluation, the certified
// spectrum at one speed, a few ms; a 2000-evaluation study <= 20 s on one
// core). Manchester coach on ballasted track.
#include <benchmark/benchmark.h>

#include "railid/design/candidate.h"
#include "railid/design/quantities.h"
#include "railid/design/tune.h"
#include "railid/io/params_json.h"
#include "railid/io/study_json.h"

namespace {

const char* const kStudy =
    RAILID_SOURCE_DIR "/datasets/studies/manchester_damping_stability.json";

// The objective of the example study at one speed: min_damping_ratio over
// 0-250 Hz from the certified spectrum.
void BM_MinDampingRatioOneSpeed250Hz(benchmark::State& state) {
  railid::Study study = railid::LoadStudyFile(kStudy);
  study.constraints.clear();
  study.speeds = {50.0};
  const std::vector<double> x = railid::StartingPoint(study);
  for (auto _ : state) {
    const railid::CandidateEvaluation e = railid::EvaluateCandidate(study, x);
    benchmark::DoNotOptimize(e.objective);
  }
}
BENCHMARK(BM_MinDampingRatioOneSpeed250Hz)->Unit(benchmark::kMillisecond);

// The same over 0-20 Hz (carbody and bogie modes only).
void BM_MinDampingRatioOneSpeed20Hz(benchmark::State& state) {
  railid::Study study = railid::LoadStudyFile(kStudy);
  study.constraints.clear();
  study.speeds = {50.0};
  study.objective.terms[0].quantity.band_hz = {0.0, 20.0};
  const std::vector<double> x = railid::StartingPoint(study);
  for (auto _ : state) {
    const railid::CandidateEvaluation e = railid::EvaluateCandidate(study, x);
    benchmark::DoNotOptimize(e.objective);
  }
}
BENCHMARK(BM_MinDampingRatioOneSpeed20Hz)->Unit(benchmark::kMillisecond);

// wheel_force_rms at one speed (1201-point PSD integral, fast FRF).
void BM_WheelForceRmsOneSpeed(benchmark::State& state) {
  railid::Parameters<double> p = railid::LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  railid::QuantitySpec q;
  q.kind = railid::QuantityKind::kWheelForceRms;
  for (auto _ : state) {
    const railid::QuantityValue v =
        railid::EvaluateQuantity(q, p, {50.0}, nullptr);
    benchmark::DoNotOptimize(v.value);
  }
}
BENCHMARK(BM_WheelForceRmsOneSpeed)->Unit(benchmark::kMillisecond);

// A whole 2000-evaluation GN_ISRES study at one speed (the example study's
// variables, objective and constraint).
void BM_Study2000EvaluationsOneSpeed(benchmark::State& state) {
  railid::Study study = railid::LoadStudyFile(kStudy);
  study.speeds = {50.0};
  study.algorithm.max_evaluations = 2000;
  study.algorithm.refine.clear();
  study.algorithm.refine_evaluations = 0;
  int evaluations = 0;
  for (auto _ : state) {
    const railid::TuneSummary s = railid::Tune(study);
    evaluations = s.evaluations;
    benchmark::DoNotOptimize(s.after.objective);
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_Study2000EvaluationsOneSpeed)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
