// SPDX-License-Identifier: MIT
// The finite-element engine against the exact engine (issue 5, "Speed"):
// the same 10 s, 2048 Hz record of the Manchester coach at 50 m/s on
// datasets/irregularity/german_low_rough.json, each as `identify simulate`
// makes it (Simulate: lead-in from the certified spectrum, profile,
// synthesis), and their cores with the lead-ins fixed (SynthesizeRecord,
// SimulateFe); ratio_fe_over_exact is FE time / exact time.
// BM_FeVsExactSameX0 gives the FE record's rms difference from the exact
// one, BM_FeStep one time step of the default Manchester window
// (continuous, discrete). Figures: docs/fe-engine.md.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <variant>

#include "railid/fe/fe_engine.h"
#include "railid/fe/fe_record.h"
#include "railid/io/irregularity_json.h"
#include "railid/io/params_json.h"
#include "railid/irregularity/irregularity.h"
#include "railid/response/record.h"
#include "railid/workflows/simulate.h"

namespace {

constexpr const char* kParams =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";
constexpr const char* kIrregularity =
    RAILID_SOURCE_DIR "/datasets/irregularity/german_low_rough.json";

railid::SimulateOptions Options(railid::SimulationEngine engine) {
  railid::SimulateOptions o;
  o.engine = engine;
  o.duration = 10.0;
  o.sample_rate = 2048.0;
  return o;
}

// Set by the exact benchmark, read by the FE one.
double& ExactSeconds() {
  static double seconds = 0.0;
  return seconds;
}

void BM_ExactEngine10s2048Hz(benchmark::State& state) {
  const railid::Parameters<double> p = railid::LoadParametersFile(kParams);
  const railid::IrregularityInput irregularity =
      railid::LoadIrregularityFile(kIrregularity);
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(
        railid::Simulate(p,
                         kParams,
                         irregularity,
                         kIrregularity,
                         Options(railid::SimulationEngine::kExact)));
    seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
            .count();
  }
  ExactSeconds() = seconds / state.iterations();
  state.counters["seconds"] = ExactSeconds();
}
BENCHMARK(BM_ExactEngine10s2048Hz)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_FeEngine10s2048Hz(benchmark::State& state) {
  const railid::Parameters<double> p = railid::LoadParametersFile(kParams);
  const railid::IrregularityInput irregularity =
      railid::LoadIrregularityFile(kIrregularity);
  railid::SimulationResult fe;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    fe = railid::Simulate(p,
                          kParams,
                          irregularity,
                          kIrregularity,
                          Options(railid::SimulationEngine::kFe));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count() /
      state.iterations();
  state.counters["seconds"] = seconds;
  state.counters["steps"] = static_cast<double>(fe.fe->steps);
  state.counters["dofs"] = fe.fe->dofs;
  state.counters["us_per_step"] = 1e6 * seconds / fe.fe->steps;
  state.counters["lead_in_s"] = fe.fe->lead_in;
  if (ExactSeconds() > 0.0) {
    state.counters["ratio_fe_over_exact"] = seconds / ExactSeconds();
  }
}
BENCHMARK(BM_FeEngine10s2048Hz)->Unit(benchmark::kSecond)->Iterations(1);

// A 2 s record at the same x0 from both engines: rms(FE - exact) over the
// exact dynamic rms, worst wheel (the accuracy behind the speed figures).
void BM_FeVsExactSameX0(benchmark::State& state) {
  const railid::Parameters<double> p = railid::LoadParametersFile(kParams);
  const railid::IrregularityInput irregularity =
      railid::LoadIrregularityFile(kIrregularity);
  railid::SimulateOptions o = Options(railid::SimulationEngine::kExact);
  o.duration = 2.0;
  o.x0 = 1100.0;
  o.force_resolution = 0.0;
  o.profile_resolution = 0.0;
  const railid::SimulationResult exact =
      railid::Simulate(p, kParams, irregularity, kIrregularity, o);
  railid::SimulationResult fe;
  for (auto _ : state) {
    o.engine = railid::SimulationEngine::kFe;
    fe = railid::Simulate(p, kParams, irregularity, kIrregularity, o);
  }
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) {
    double d2 = 0.0, e2 = 0.0;
    const auto& e = exact.dataset.record.contact_force[i];
    const auto& f = fe.dataset.record.contact_force[i];
    double static_force = 0.0;
    for (double x : e) static_force += x;
    static_force /= e.size();
    for (std::size_t n = 0; n < e.size(); ++n) {
      d2 += (f[n] - e[n]) * (f[n] - e[n]);
      e2 += (e[n] - static_force) * (e[n] - static_force);
    }
    worst = std::max(worst, std::sqrt(d2 / e2));
  }
  state.counters["rms_diff_over_rms"] = worst;
}
BENCHMARK(BM_FeVsExactSameX0)->Unit(benchmark::kSecond)->Iterations(1);

// The engines' cores on one profile, lead-ins fixed (the certified
// spectrum behind both is left out): SynthesizeRecord with the exact
// engine's 20.4 s, SimulateFe with its 7.64 s static-start lead-in.
struct CoreInputs {
  railid::Parameters<double> p = railid::LoadParametersFile(kParams);
  railid::SampledProfile profile;
  double x0 = 1100.0;
  CoreInputs() {
    const railid::IrregularitySpec spec = std::get<railid::IrregularitySpec>(
        railid::LoadIrregularityFile(kIrregularity));
    const double dx = p.v / (2 * 2048.0);
    const double lo = std::floor((x0 - 20.4 * p.v - 20.0) / dx) * dx;
    profile = railid::SampleIrregularity(
        spec, lo, dx, static_cast<std::size_t>((x0 + 11.0 * p.v - lo) / dx));
  }
};

double& ExactCoreSeconds() {
  static double seconds = 0.0;
  return seconds;
}

void BM_ExactSynthesisCore(benchmark::State& state) {
  const CoreInputs in;
  const railid::CoupledModel model = railid::BuildCoupledModel(in.p);
  railid::SynthesisOptions o;
  o.sample_rate = 2048.0;
  o.samples = 20480;
  o.lead_in = 20.4;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    benchmark::DoNotOptimize(railid::SynthesizeRecord(
        model,
        [&](double x) { return railid::EvaluateProfile(in.profile, x); },
        in.x0,
        o));
  }
  ExactCoreSeconds() =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count() /
      state.iterations();
}
BENCHMARK(BM_ExactSynthesisCore)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_FeSimulateCore(benchmark::State& state) {
  const CoreInputs in;
  railid::FeOptions o;
  o.sample_rate = 2048.0;
  o.samples = 20480;
  o.lead_in = 7.64;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    benchmark::DoNotOptimize(railid::SimulateFe(
        in.p,
        railid::ContinuousSupport(in.p),
        [&](double x) { return railid::EvaluateProfile(in.profile, x); },
        in.x0,
        o));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count() /
      state.iterations();
  if (ExactCoreSeconds() > 0.0)
    state.counters["ratio_fe_over_exact"] = seconds / ExactCoreSeconds();
}
BENCHMARK(BM_FeSimulateCore)->Unit(benchmark::kSecond)->Iterations(1);

void BM_FeStep(benchmark::State& state) {
  const railid::Parameters<double> p = railid::LoadParametersFile(kParams);
  railid::FeOptions o;
  const railid::FeSupport support =
      state.range(0) ? railid::DiscreteSupport() : railid::ContinuousSupport(p);
  railid::FeEngine engine(
      p, support, railid::PlanFeDiscretisation(p, support, o));
  engine.StartStatic(0.0, railid::FeWheelInput());
  const std::array<double, 4> r{};
  for (auto _ : state) engine.Step(r);
  state.counters["dofs"] = engine.dofs();
}
BENCHMARK(BM_FeStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
