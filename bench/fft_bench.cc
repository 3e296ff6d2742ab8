// SPDX-License-Identifier: MIT
// Real forward FFTs of record-like lengths: a prime (16381), a power of two
// (16384) and 3 5 7 156 = 16380, by Eigen's FFT (kissfft, O(n p) for a
// prime factor p: the code path before AnySizeFft) and by AnySizeFft
// (issue 16). Also the threshold kDirectFftMaxPrimeFactor: Eigen's FFT
// against Bluestein at lengths n = 512 p and 729 p (argument p).
#include <benchmark/benchmark.h>

#include <complex>
#include <random>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "railid/numerics/any_size_fft.h"

namespace {

// n = kScale * the argument.
template <std::size_t kScale>
std::vector<double> Signal(const benchmark::State& state) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(kScale * state.range(0));
  for (double& v : x) v = u(rng);
  return x;
}

template <std::size_t kScale>
void BM_EigenFftForward(benchmark::State& state) {
  const std::vector<double> x = Signal<kScale>(state);
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<std::complex<double>> X;
  for (auto _ : state) {
    fft.fwd(X, x);
    benchmark::DoNotOptimize(X.data());
  }
}

template <std::size_t kScale, railid::FftAlgorithm kAlgorithm>
void BM_AnySizeFftForward(benchmark::State& state) {
  const std::vector<double> x = Signal<kScale>(state);
  const railid::AnySizeFft plan(x.size(), kAlgorithm);
  railid::FftScratch scratch;
  std::vector<std::complex<double>> X(x.size() / 2 + 1);
  for (auto _ : state) {
    plan.Forward(x.data(), X.data(), &scratch);
    benchmark::DoNotOptimize(X.data());
  }
  state.counters["bluestein"] = plan.bluestein();
}

// Two wheels per transform, as the record residual does them.
void BM_AnySizeFftForwardPair(benchmark::State& state) {
  const std::vector<double> x = Signal<1>(state);
  const railid::AnySizeFft plan(x.size());
  railid::FftScratch scratch;
  std::vector<std::complex<double>> X(x.size() / 2 + 1), Y(X.size());
  for (auto _ : state) {
    plan.Forward(x.data(), x.data(), X.data(), Y.data(), &scratch);
    benchmark::DoNotOptimize(Y.data());
  }
}

constexpr railid::FftAlgorithm kAuto = railid::FftAlgorithm::kAuto;
constexpr railid::FftAlgorithm kBluestein = railid::FftAlgorithm::kBluestein;

void RecordLengths(benchmark::internal::Benchmark* b) {
  for (int n : {16381, 16384, 16380}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

void PrimeFactors(benchmark::internal::Benchmark* b) {
  for (int p : {7, 31, 37, 61, 127, 257}) b->Arg(p);
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK_TEMPLATE(BM_EigenFftForward, 1)->Apply(RecordLengths);
BENCHMARK_TEMPLATE(BM_AnySizeFftForward, 1, kAuto)->Apply(RecordLengths);
BENCHMARK(BM_AnySizeFftForwardPair)->Apply(RecordLengths);
BENCHMARK_TEMPLATE(BM_EigenFftForward, 512)->Apply(PrimeFactors);
BENCHMARK_TEMPLATE(BM_AnySizeFftForward, 512, kBluestein)->Apply(PrimeFactors);
BENCHMARK_TEMPLATE(BM_EigenFftForward, 729)->Apply(PrimeFactors);
BENCHMARK_TEMPLATE(BM_AnySizeFftForward, 729, kBluestein)->Apply(PrimeFactors);

}  // namespace
