// SPDX-License-Identifier: MIT
// Cost of the layered-track Green's function (issue 17): the labelled roots
// of P6 / P8 and the 4x4 receptance matrix at one w, i.e. the track part of
// one evaluation of det C(w) on a layered track. Goal (issue 17): two layers
// <= 3 us per (xi-set, w).
#include <benchmark/benchmark.h>

#include <array>

#include "railid/params/parameters.h"
#include "railid/track/layered_green_function.h"

namespace railid {
namespace {

// The published Zhai set (docs/parameters.md) at 50 m/s and a lightly damped
// 45 Hz point, as green_function_bench.cc.
TrackParameters<double> Track(FoundationModel model) {
  TrackParameters<double> t;
  t.E = 2.059e11;
  t.I = 6.434e-5;
  t.rho = 7850.0;
  t.A = 121.28 / t.rho;
  t.foundation = model;
  if (model == FoundationModel::kTwoLayer) {
    t.layers.s_ballast = 1.653e8;  // ballast and subgrade in series
    t.layers.k_ballast = 6.79e4;
  }
  return t;
}
constexpr double kSpeed = 50.0;
const Complex<double> kFrequency(-20.0, 285.0);

void Roots(benchmark::State& state, FoundationModel model) {
  const TrackParameters<double> t = Track(model);
  for (auto _ : state) {
    benchmark::DoNotOptimize(SolveLayeredRoots(t, kSpeed, kFrequency));
  }
}

void RootsAndReceptanceMatrix(benchmark::State& state, FoundationModel model) {
  const TrackParameters<double> t = Track(model);
  const std::array<double, 4> L = Derive(Parameters<double>()).L;
  for (auto _ : state) {
    const LayeredRoots<double> roots = SolveLayeredRoots(t, kSpeed, kFrequency);
    benchmark::DoNotOptimize(LayeredReceptanceMatrix(roots, L));
  }
}

void BM_TwoLayerRoots(benchmark::State& state) {
  Roots(state, FoundationModel::kTwoLayer);
}
BENCHMARK(BM_TwoLayerRoots);

void BM_ThreeLayerRoots(benchmark::State& state) {
  Roots(state, FoundationModel::kThreeLayer);
}
BENCHMARK(BM_ThreeLayerRoots);

void BM_TwoLayerRootsAndReceptanceMatrix(benchmark::State& state) {
  RootsAndReceptanceMatrix(state, FoundationModel::kTwoLayer);
}
BENCHMARK(BM_TwoLayerRootsAndReceptanceMatrix);

void BM_ThreeLayerRootsAndReceptanceMatrix(benchmark::State& state) {
  RootsAndReceptanceMatrix(state, FoundationModel::kThreeLayer);
}
BENCHMARK(BM_ThreeLayerRootsAndReceptanceMatrix);

}  // namespace
}  // namespace railid
