// SPDX-License-Identifier: MIT
// Cost of the certified zero finder (numerics/zero_finder.h): evaluations of
// D and time for KVB 1.4.5, prod_{k=1}^{10} (w - k) in [-1, 11] x [-1, 1]
// (counting alone, and locating all ten zeros), and for the 24 zeros of the
// annular combustion chamber. One evaluation of the product (ten complex
// logs) costs ~0.5 us, most of the time measured; for an expensive D
// (a determinant) multiply the evaluation counts by its cost.
#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>

#include "railid/numerics/winding.h"
#include "railid/numerics/zero_finder.h"

namespace railid {
namespace {

using Cx = std::complex<double>;

AnalyticSample Product1To10(Cx w) {
  AnalyticSample s;
  for (int k = 1; k <= 10; ++k) {
    s.log_value += std::log(w - double(k));
    s.log_derivative += 1.0 / (w - double(k));
  }
  s.ok = true;
  return s;
}

AnalyticSample AnnularCombustion(Cx w) {
  const double a = -0.19435, b = 1000.41, c = 522463.0, t = 0.005;
  const Cx e = b * std::exp(-t * w);
  const Cx value = w * w + a * w + e + c;
  AnalyticSample s;
  s.log_value = std::log(value);
  s.log_derivative = (2.0 * w + a - t * e) / value;
  s.ok = true;
  return s;
}

const Rectangle kProductBox{-1, 11, -1, 1};
const Rectangle kCombustionBox{-15000, 5000, -15000, 15000};

void BM_CountZerosProduct10(benchmark::State& state) {
  const AnalyticFunction f = Product1To10;
  WindingResult result;
  for (auto _ : state) {
    result = CountZeros(f, kProductBox);
    benchmark::DoNotOptimize(result.count);
  }
  state.counters["evaluations"] = result.evaluations;
  state.counters["zeros"] = result.count;
}
BENCHMARK(BM_CountZerosProduct10)->Unit(benchmark::kMicrosecond);

void BM_FindZerosProduct10(benchmark::State& state) {
  const AnalyticFunction f = Product1To10;
  ZeroFinderResult result;
  for (auto _ : state) {
    result = FindZeros(f, kProductBox);
    benchmark::DoNotOptimize(result.zeros.data());
  }
  state.counters["evaluations"] = result.evaluations;
  state.counters["boxes"] = result.boxes;
  state.counters["zeros"] = result.found_count;
  state.counters["certified"] = result.certified;
}
BENCHMARK(BM_FindZerosProduct10)->Unit(benchmark::kMicrosecond);

void BM_FindZerosAnnularCombustion(benchmark::State& state) {
  const AnalyticFunction f = AnnularCombustion;
  ZeroFinderResult result;
  for (auto _ : state) {
    result = FindZeros(f, kCombustionBox);
    benchmark::DoNotOptimize(result.zeros.data());
  }
  state.counters["evaluations"] = result.evaluations;
  state.counters["boxes"] = result.boxes;
  state.counters["zeros"] = result.found_count;
  state.counters["certified"] = result.certified;
}
BENCHMARK(BM_FindZerosAnnularCombustion)->Unit(benchmark::kMicrosecond);

// One evaluation of the product, for the per-evaluation share of the times.
void BM_EvaluateProduct10(benchmark::State& state) {
  const AnalyticFunction f = Product1To10;
  Cx w(5.3, 0.7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(f(w));
  }
}
BENCHMARK(BM_EvaluateProduct10);

}  // namespace
}  // namespace railid
