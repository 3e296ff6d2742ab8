// SPDX-License-Identifier: MIT
// Record synthesis (forced-response issue goal: a 10 s, 2048 Hz record in
// <= 50 ms on one core). The lead-in is fixed at the Manchester coach's
// required 20.4 s so that the figure is the synthesis alone; the lead-in
// computation (a certified spectrum) is measured separately.
#include <benchmark/benchmark.h>

#include <cmath>

#include "railid/io/params_json.h"
#include "railid/irregularity/irregularity.h"
#include "railid/irregularity/spectra.h"
#include "railid/response/record.h"

namespace {

railid::Parameters<double> Manchester() {
  return railid::LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
}

void BM_SynthesizeRecord10s2048Hz(benchmark::State& state) {
  const railid::CoupledModel model = railid::BuildCoupledModel(Manchester());
  railid::SynthesisOptions options;
  options.sample_rate = 2048.0;
  options.samples = 20480;
  options.lead_in = 20.4;
  options.oversampling = static_cast<int>(state.range(0));
  const double x0 = 1100.0;
  const auto span = railid::IrregularitySpan(model, x0, options);
  railid::SampledProfile profile;
  profile.dx = 0.01;
  profile.x_start = std::floor(span[0]);
  profile.values = railid::GenerateProfileAt(
      railid::IrregularitySpectrum::kGermanLow,
      0.5,
      80.0,
      profile.x_start,
      profile.dx,
      static_cast<std::size_t>((span[1] - profile.x_start) / profile.dx) + 2,
      1);
  options.coverage_end = profile.x_end();
  for (auto _ : state) {
    benchmark::DoNotOptimize(railid::SynthesizeRecord(
        model,
        [&](double x) { return railid::EvaluateProfile(profile, x); },
        x0,
        options));
  }
}
BENCHMARK(BM_SynthesizeRecord10s2048Hz)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);

void BM_RequiredLeadIn(benchmark::State& state) {
  const railid::Parameters<double> p = Manchester();
  for (auto _ : state) benchmark::DoNotOptimize(railid::RequiredLeadIn(p));
}
BENCHMARK(BM_RequiredLeadIn)->Unit(benchmark::kMillisecond);

}  // namespace
