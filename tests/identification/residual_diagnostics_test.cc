// SPDX-License-Identifier: MIT
// Model-mismatch diagnostics. The statistics against their null
// distribution (simulated white complex noise: false alarms, detection of a
// line and of a common component), then the issue's acceptance item 4: a
// fit to the bundled FE-engine record (discrete sleepers, Hertz contact)
// recovers s within 10 % of the equivalent continuous stiffness and is
// flagged as a model mismatch, while a correctly specified noisy record of
// the exact engine is "consistent with noise".
#include "railid/identification/residual_diagnostics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "railid/fe/fe_equivalent.h"
#include "railid/identification/fit.h"
#include "railid/io/dataset_json.h"
#include "testing/synthetic_dataset.h"

namespace railid {
namespace residual_diagnostics_test {

// Acceptance item 4: recovered s against the equivalent continuous
// stiffness of the discrete supports (fe_equivalent.h), relative.
constexpr double kEquivalentStiffnessTolerance = 0.10;
// Null-hypothesis draws; with a family-wise false alarm of 1e-3 per test
// (3 tests) the expected number of alarms is 0.3 and P(>= 3) = 4e-3.
constexpr int kNullDraws = 100;
constexpr int kMaxNullAlarms = 2;

// A residual spectrum of white complex Gaussian noise (E|e|^2 = 2 sigma^2):
// 4 s at 2048 Hz, 2-800 Hz, v = 50 m/s.
ResidualSpectrum WhiteNoise(std::mt19937_64* rng, double sigma = 100.0) {
  ResidualSpectrum s;
  s.sample_rate = 2048.0;
  s.samples = 8192;
  s.first_bin = 8;
  s.speed = 50.0;
  std::normal_distribution<double> normal(0.0, sigma);
  for (int i = 0; i < 4; ++i)
    for (int k = s.first_bin; k <= 3200; ++k)
      s.e[i].emplace_back(normal(*rng), normal(*rng));
  return s;
}

TEST(ResidualDiagnostics, WhiteNoiseIsConsistentWithNoise) {
  std::mt19937_64 rng(7);
  int alarms = 0;
  for (int draw = 0; draw < kNullDraws; ++draw) {
    const ResidualDiagnostics d =
        DiagnoseResidual(WhiteNoise(&rng), ResidualDiagnosticsOptions());
    alarms += d.mismatch;
    if (draw == 0) {
      EXPECT_EQ(d.verdict, ModelVerdict::kConsistentWithNoise);
      EXPECT_TRUE(d.notes.empty());
      for (double sigma : d.noise_sigma) EXPECT_NEAR(sigma / 100.0, 1.0, 0.1);
      // 83.3 .. 666.7 Hz: 750 Hz +- 10 % leaves the band.
      EXPECT_EQ(d.lines.size(), 4u * 8u);
      EXPECT_EQ(d.pairs.size(), 6u);
    }
  }
  EXPECT_LE(alarms, kMaxNullAlarms);
}

TEST(ResidualDiagnostics, TooFewBinsAreNotTestedRatherThanJudged) {
  std::mt19937_64 rng(10);
  ResidualSpectrum s = WhiteNoise(&rng);
  for (auto& e : s.e) e.resize(40);  // 2-12 Hz of a 4 s record
  const ResidualDiagnostics d =
      DiagnoseResidual(s, ResidualDiagnosticsOptions());
  EXPECT_EQ(d.verdict, ModelVerdict::kNotTested);
  EXPECT_FALSE(d.mismatch);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("40 frequency bins"), std::string::npos);
}

TEST(ResidualDiagnostics, FindsASleeperPassingLine) {
  // A line at v/a = 83.33 Hz (between two bins) of 29.5 times the mean
  // noise power of a bin, in the two bins around it: twice the limit (~15).
  std::mt19937_64 rng(8);
  ResidualSpectrum s = WhiteNoise(&rng);
  const double f = 50.0 / 0.6;
  const double k = f * s.samples / s.sample_rate - s.first_bin;  // 325.3
  const int lo = static_cast<int>(k);
  s.e[2][lo] += std::complex<double>(500.0, 300.0);
  s.e[2][lo + 1] += std::complex<double>(-400.0, 300.0);
  const ResidualDiagnostics d =
      DiagnoseResidual(s, ResidualDiagnosticsOptions());
  EXPECT_TRUE(d.mismatch);
  EXPECT_FALSE(d.no_lines);
  EXPECT_TRUE(d.independent);
  int found = 0;
  for (const std::string& note : d.notes)
    found += note.find("at 83.33 Hz = 1 v/a") != std::string::npos;
  EXPECT_EQ(found, 1);
  for (const LineCheck& c : d.lines) {
    EXPECT_EQ(c.ratio >= c.threshold, c.wheel == 2 && c.harmonic == 1)
        << c.frequency_hz << " Hz, wheel " << c.wheel + 1;
  }
}

TEST(ResidualDiagnostics, FindsAComponentCommonToTwoWheels) {
  // Wheel 2 carries wheel 1's noise delayed by 0.05 s plus its own: a
  // correlation of 1/sqrt(2) at lag 0.05 s (102.4 samples: found on the
  // quarter-sample lag grid).
  std::mt19937_64 rng(9);
  ResidualSpectrum s = WhiteNoise(&rng);
  for (int b = 0; b < s.bins(); ++b) {
    const double phase = -2.0 * M_PI * s.frequency(b) * 0.05;
    s.e[1][b] += s.e[0][b] * std::polar(1.0, phase);
  }
  const ResidualDiagnostics d =
      DiagnoseResidual(s, ResidualDiagnosticsOptions());
  EXPECT_FALSE(d.independent);
  const PairCheck& p = d.pairs[0];  // wheels 1, 2
  EXPECT_NEAR(p.correlation, std::sqrt(0.5), 0.05);
  EXPECT_NEAR(std::abs(p.lag_s), 0.05, 0.25 / s.sample_rate);
}

// u of a fit's estimate.
std::vector<double> EstimateU(const FitSummary& r) {
  std::vector<double> u;
  for (std::size_t m = 0; m < r.free.size(); ++m)
    u.push_back(r.free[m].Normalised(r.estimate[m]));
  return u;
}

// The figures of docs/identification.md.
void Print(const ResidualDiagnostics& d) {
  const BandCheck& b = d.worst_band;
  double line = 0.0, line_limit = 0.0, rho = 0.0;
  for (const LineCheck& c : d.lines)
    if (c.ratio > line) line = c.ratio, line_limit = c.threshold;
  for (const PairCheck& p : d.pairs) rho = std::max(rho, p.correlation);
  std::printf(
      "%s: worst band wheel %d %.4g-%.4g Hz %.3gx (limit %.3g); strongest "
      "line %.3gx (limit %.3g); largest |rho| %.3g (limit %.3g); "
      "unexplained %.3g %.3g %.3g %.3g\n",
      ToString(d.verdict),
      b.wheel + 1,
      b.f_lo,
      b.f_hi,
      b.ratio,
      b.threshold,
      line,
      line_limit,
      rho,
      d.correlation_threshold,
      d.unexplained_fraction[0],
      d.unexplained_fraction[1],
      d.unexplained_fraction[2],
      d.unexplained_fraction[3]);
}

ResidualDiagnostics Diagnose(const Dataset& d, const FitSummary& r) {
  ResidualOptions o;
  o.band_hz = r.band_hz;
  const RecordResidual residual(d, r.free, o);
  return DiagnoseFit(residual, EstimateU(r), ResidualDiagnosticsOptions());
}

TEST(ResidualDiagnostics, NoisyExactEngineRecordIsConsistentWithNoise) {
  // Correctly specified: the exact engine's record with 5 % white noise.
  const Dataset d = testing::SyntheticDataset(2.0, 0.05, 21);
  FitOptions o;
  o.method = FitMethod::kLocal;
  const FitSummary r = Fit(d, o);
  const ResidualDiagnostics diag = Diagnose(d, r);
  Print(diag);
  EXPECT_EQ(diag.verdict, ModelVerdict::kConsistentWithNoise)
      << (diag.notes.empty() ? "" : diag.notes[0]);
  EXPECT_TRUE(diag.flat && diag.no_lines && diag.independent);
  // The median-based noise level is the fit's sigma (same white noise).
  for (double sigma : diag.noise_sigma) EXPECT_NEAR(sigma / r.uncertainty.sigma, 1.0, 0.1);
}

TEST(ResidualDiagnostics, FeRecordGivesTheEquivalentStiffnessAndAMismatch) {
  Dataset d =
      LoadDatasetFile(RAILID_SOURCE_DIR
                      "/datasets/synthetic/"
                      "manchester_discrete_hertz_german_low_50ms_noise0.json");
  FitOptions o;
  o.method = FitMethod::kLocal;
  const FitSummary r = Fit(d, o);
  ASSERT_EQ(r.free[0].name, "s");
  ASSERT_EQ(r.free[1].name, "k");

  // Where the record informs s: the sensitivity-weighted equivalent
  // (docs/identification.md), with the FE engine's default seats.
  ResidualOptions ro;
  ro.band_hz = r.band_hz;
  const RecordResidual residual(d, r.free, ro);
  const std::vector<double> u = EstimateU(r);
  const ResidualSpectrum spectrum = ResidualSpectrumAt(residual, u);
  std::vector<double> f;
  for (int b = 0; b < spectrum.bins(); ++b) f.push_back(spectrum.frequency(b));
  const FeSupport support = DiscreteSupport();
  const std::vector<double> w = SensitivitySpectrum(residual, u, 0);
  const EquivalentSupport eq =
      WeightedEquivalentSupport(support.seat, support.spacing, f, w);
  // Where the weights sit (docs): quartiles and the share below 20 Hz.
  double total = 0.0, below20 = 0.0, run = 0.0;
  for (std::size_t b = 0; b < w.size(); ++b) {
    total += w[b];
    if (f[b] < 20.0) below20 += w[b];
  }
  std::array<double, 3> quartile{};
  for (std::size_t b = 0, q = 0; b < w.size() && q < 3; ++b) {
    run += w[b];
    while (q < 3 && run >= 0.25 * (q + 1) * total) quartile[q++] = f[b];
  }
  std::printf("s sensitivity: quartiles %.4g %.4g %.4g Hz, %.3g below 20 Hz\n",
              quartile[0],
              quartile[1],
              quartile[2],
              below20 / total);
  const EquivalentSupport st =
      StaticEquivalentSupport(support.seat, support.spacing);
  std::printf(
      "fitted s %.4g k %.4g sH %.4g kH %.4g; equivalent s %.4g k %.4g;"
      " static s %.4g k %.4g; nrmse %.3f %.3f %.3f %.3f\n",
      r.estimate[0],
      r.estimate[1],
      r.estimate[2],
      r.estimate[3],
      eq.s,
      eq.k,
      st.s,
      st.k,
      r.quality.nrmse_time[0],
      r.quality.nrmse_time[1],
      r.quality.nrmse_time[2],
      r.quality.nrmse_time[3]);
  EXPECT_NEAR(r.estimate[0] / eq.s, 1.0, kEquivalentStiffnessTolerance);

  const ResidualDiagnostics diag = DiagnoseResidual(spectrum, {});
  Print(diag);
  for (const std::string& note : diag.notes) std::printf("%s\n", note.c_str());
  EXPECT_EQ(diag.verdict, ModelVerdict::kModelMismatch);
  EXPECT_FALSE(diag.no_lines) << "the sleeper-passing line";
  EXPECT_FALSE(diag.flat);
}

}  // namespace residual_diagnostics_test
}  // namespace railid
