// SPDX-License-Identifier: MIT
// Cost of one evaluation of the characteristic functions (paper sec. 4,
// eq. 20): the coupled 14 x 14 block determinant and the paper's 6 x 6 C(w),
// each with D'/D, for the Manchester coach on ballasted track at 50 m/s,
// plus their parts (the Jet track receptance and the matrix assembly).
#include <benchmark/benchmark.h>

#include <complex>
#include <string>

#include "railid/coupled/characteristic.h"
#include "railid/io/params_json.h"

namespace railid {
namespace {

std::string DataSet(const std::string& name) {
  return RAILID_SOURCE_DIR "/datasets/params/" + name;
}

const CoupledModel& Model() {
  static const CoupledModel model = BuildCoupledModel(
      LoadParametersFile(DataSet("manchester_ballasted.json")));
  return model;
}

// A typical point: near the wheelset-track mode at 45 Hz.
const std::complex<double> kFrequency(-20.0, 285.0);

void BM_TrackReceptance(benchmark::State& state) {
  const CoupledModel& model = Model();
  std::complex<double> w = kFrequency;
  ReceptanceMatrix4 G, dG;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(TrackReceptance(model, w, &G, &dG));
    benchmark::DoNotOptimize(G);
  }
}
BENCHMARK(BM_TrackReceptance);

void BM_CoupledBlockMatrix(benchmark::State& state) {
  const CoupledModel& model = Model();
  std::complex<double> w = kFrequency;
  CoupledMatrix A, dA;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(CoupledBlockMatrix(model, w, &A, &dA));
    benchmark::DoNotOptimize(A);
  }
}
BENCHMARK(BM_CoupledBlockMatrix);

void BM_EvaluateCoupled(benchmark::State& state) {
  const CoupledModel& model = Model();
  std::complex<double> w = kFrequency;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(EvaluateCoupled(model, w));
  }
}
BENCHMARK(BM_EvaluateCoupled);

void BM_PaperCharacteristicMatrix(benchmark::State& state) {
  const CoupledModel& model = Model();
  std::complex<double> w = kFrequency;
  PaperMatrix C, dC;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(PaperCharacteristicMatrix(model, w, &C, &dC));
    benchmark::DoNotOptimize(C);
  }
}
BENCHMARK(BM_PaperCharacteristicMatrix);

void BM_EvaluatePaper6x6(benchmark::State& state) {
  const CoupledModel& model = Model();
  std::complex<double> w = kFrequency;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(EvaluatePaper6x6(model, w));
  }
}
BENCHMARK(BM_EvaluatePaper6x6);

void BM_EvaluateMovingMass(benchmark::State& state) {
  const TrackParameters<double> track = Model().params.track;
  std::complex<double> w = kFrequency;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(EvaluateMovingMass(track, 50.0, 1500.0, w));
  }
}
BENCHMARK(BM_EvaluateMovingMass);

}  // namespace
}  // namespace railid
