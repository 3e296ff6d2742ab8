// SPDX-License-Identifier: MIT
// identify fit on a 10 s, 4-channel, 2048 Hz record of the Manchester coach
// (50 m/s, German low + rail roughness, 2 % noise), four free parameters
// (s, k, sH, kH). Goals of the identification issue: <= 1 s local, <= 10 s
// global, one core. Local starts a factor 2 off in every parameter; global
// sees the box [truth / 4, 4 truth] only. Also one residual evaluation with
// its Jacobian for record lengths of any prime factors.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "railid/identification/fit.h"
#include "railid/identification/record_residual.h"
#include "railid/io/irregularity_json.h"
#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"

namespace {

// The bundled datasets' irregularity (German low, 0.5-80 m, plus Sato's rail
// roughness on its own 3-500 mm band), as `identify simulate` would use it.
railid::Dataset Record(double duration = 10.0) {
  railid::Parameters<double> p = railid::LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  p.contact.kH = 5e4;
  const railid::IrregularitySpec spec =
      std::get<railid::IrregularitySpec>(railid::LoadIrregularityFile(
          RAILID_SOURCE_DIR "/datasets/irregularity/german_low_rough.json"));
  railid::SimulateOptions o;
  o.duration = duration;  // n = round(T f_s)
  o.noise_relative = 0.02;
  return railid::Simulate(p, "P.json", spec, "", o).dataset;
}

// Counters: the fit's own clock, its iterations and residual evaluations,
// and the largest relative error of the estimates against the truth.
void Run(const railid::Dataset& d,
         const railid::FitOptions& o,
         benchmark::State& state) {
  railid::FitSummary summary;
  for (auto _ : state) summary = railid::Fit(d, o);
  state.counters["fit_time_s"] = summary.time_s;
  state.counters["iterations"] = summary.local.iterations;
  state.counters["evaluations"] = summary.evaluations;
  const double truth[] = {9.4e7, 5.3e4, 2.22e9, 5e4};
  double worst = 0.0;
  for (int m = 0; m < 4; ++m)
    worst =
        std::max(worst, std::abs(summary.estimate[m] - truth[m]) / truth[m]);
  state.counters["max_rel_error"] = worst;
  for (int m = 0; m < 4; ++m)
    state.counters["est_" + summary.free[m].name] = summary.estimate[m];
}

void BM_FitLocal4Parameters10s(benchmark::State& state) {
  railid::Dataset d = Record();
  d.params.track.s *= 2.0;
  d.params.track.k *= 0.5;
  d.params.contact.sH *= 2.0;
  d.params.contact.kH *= 0.5;
  railid::FitOptions o;
  o.method = railid::FitMethod::kLocal;
  Run(d, o, state);
}
BENCHMARK(BM_FitLocal4Parameters10s)->Unit(benchmark::kSecond)->Iterations(1);

void BM_FitGlobal4Parameters10s(benchmark::State& state) {
  railid::Dataset d = Record();
  railid::FitOptions o;
  o.method = railid::FitMethod::kGlobal;
  o.global_evaluations = 150;
  const double truth[] = {9.4e7, 5.3e4, 2.22e9, 5e4};
  const char* names[] = {"s", "k", "sH", "kH"};
  for (int m = 0; m < 4; ++m)
    o.bounds.push_back({names[m], {truth[m] / 4.0, truth[m] * 4.0}});
  d.params.track.s = truth[0] / 4.0;
  d.params.track.k = truth[1] * 4.0;
  d.params.contact.sH = truth[2] / 4.0;
  d.params.contact.kH = truth[3] * 4.0;
  Run(d, o, state);
}
BENCHMARK(BM_FitGlobal4Parameters10s)->Unit(benchmark::kSecond)->Iterations(1);

// RecordResidual::Evaluate with its 4-column Jacobian (one iteration of a
// fit) for n = 16381 (prime), 16384 = 2^14 and 16380 = 3 5 7 156 samples at
// 2048 Hz: the record DFT of length n is O(n log n) for any n (issue 16:
// within 1.5x of each other).
void BM_RecordResidualEvaluateJacobian(benchmark::State& state) {
  const railid::Dataset d = Record(state.range(0) / 2048.0);
  const std::vector<railid::FreeParameter> free =
      railid::MakeFreeParameters({"s", "k", "sH", "kH"}, {}, d.params, "", "");
  const railid::RecordResidual residual(d, free, {});
  const std::vector<double> u = {0.45, 0.5, 0.42, 0.6};
  std::vector<double> e(residual.num_residuals());
  std::vector<double> J(e.size() * free.size());
  for (auto _ : state)
    benchmark::DoNotOptimize(residual.Evaluate(u.data(), e.data(), J.data()));
  state.counters["samples"] = static_cast<double>(d.record.size());
}
BENCHMARK(BM_RecordResidualEvaluateJacobian)
    ->Arg(16381)
    ->Arg(16384)
    ->Arg(16380)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
