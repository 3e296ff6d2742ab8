// SPDX-License-Identifier: MIT
// identify profile throughput (windows per second of wall-clock time) at 1
// and 2 threads on the same record: the Manchester coach at 50 m/s, German
// low + rail roughness, exact engine, 2 % noise, 24 s at 256 Hz (1200 m of
// track): 23 windows of 100 m every 50 m, free s and k, chains of 2 windows
// (12 chains, so that two threads share them evenly). Acceptance 2 of the
// line-profile issue: -j 2 >= 1.7 x the throughput of -j 1 on two cores.
#include <benchmark/benchmark.h>

#include <variant>

#include "railid/io/irregularity_json.h"
#include "railid/io/params_json.h"
#include "railid/identification/line_profile.h"
#include "railid/workflows/simulate.h"

namespace {

const railid::Dataset& Record() {
  static const railid::Dataset dataset = [] {
    railid::Parameters<double> p = railid::LoadParametersFile(
        RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
    p.contact.kH = 5e4;
    const railid::IrregularitySpec spec =
        std::get<railid::IrregularitySpec>(railid::LoadIrregularityFile(
            RAILID_SOURCE_DIR "/datasets/irregularity/german_low_rough.json"));
    railid::SimulateOptions o;
    o.duration = 24.0;
    o.sample_rate = 256.0;
    o.noise_relative = 0.02;
    return railid::Simulate(p, "P.json", spec, "", o).dataset;
  }();
  return dataset;
}

void BM_Profile(benchmark::State& state) {
  const railid::Dataset& d = Record();
  railid::LineProfileOptions o;
  o.chain = 2;
  o.fit.free = {"s", "k"};
  const int threads = static_cast<int>(state.range(0));
  railid::LineProfileSummary s;
  for (auto _ : state) s = railid::FitLineProfile(d, o, threads);
  state.counters["windows"] = static_cast<double>(s.windows.size());
  state.counters["windows_per_s"] = benchmark::Counter(
      static_cast<double>(s.windows.size()) * state.iterations(),
      benchmark::Counter::kIsRate);
  state.counters["fallbacks"] = s.fallbacks;
}
BENCHMARK(BM_Profile)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
