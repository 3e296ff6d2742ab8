// SPDX-License-Identifier: MIT
// Design quantities against references they do not produce: the ISO 8041
// value of W_b, the profile variance of spectra.h, hand statics, the rms of
// a long simulated record (workflows/simulate.h), and the track's critical
// speed v_cr.
#include "railid/design/quantities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"

namespace railid {
namespace quantities_test {

const std::string kManchester =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";
constexpr double kPi = 3.14159265358979323846;

QuantitySpec Forced(QuantityKind kind) {
  QuantitySpec q;
  q.kind = kind;
  q.band_hz = {0.0, 250.0};
  q.spectrum = IrregularitySpectrum::kGermanLow;
  DefaultWavelengthBand(q.spectrum, &q.wavelength_min, &q.wavelength_max);
  return q;
}

TEST(WbWeighting, MatchesTheIso8041ValueAt100RadPerSecond) {
  // ISO 8041 quotes |W_b| = 0.8126 at the reference angular frequency
  // 100 rad/s (15.915 Hz); 4 digits published.
  constexpr double kPublishedDigitsTolerance = 6e-5;
  EXPECT_NEAR(
      WbWeighting(100.0 / (2.0 * kPi)), 0.8126, kPublishedDigitsTolerance);
  // Band limits: well below 0.4 Hz and above 100 Hz the weighting vanishes.
  EXPECT_LT(WbWeighting(0.01), 1e-3);
  EXPECT_LT(WbWeighting(5000.0), 1e-3);
}

TEST(TimeFrequencyPsd, IntegratesToTheProfileVariance) {
  // int S_t(f) df over f = v / lambda must give the spatial variance
  // IrregularityRms^2 (adaptive Simpson in Omega, spectra.h), whatever v.
  const QuantitySpec q = Forced(QuantityKind::kWheelForceRms);
  for (double v : {20.0, 83.0}) {
    const double lo = v / q.wavelength_max, hi = v / q.wavelength_min;
    const int n = 200000;  // trapezoid in ln f, fine enough for 1e-7
    const double h = std::log(hi / lo) / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double f = lo * std::exp(h * k);
      sum += (k == 0 || k == n ? 0.5 : 1.0) * h * f * TimeFrequencyPsd(q, v, f);
    }
    const double rms =
        IrregularityRms(q.spectrum, q.wavelength_min, q.wavelength_max);
    constexpr double kQuadratureTolerance = 1e-6;
    EXPECT_NEAR(sum / (rms * rms), 1.0, kQuadratureTolerance) << "v = " << v;
  }
}

TEST(StaticSuspensionDeflection, MatchesTheStaticallyDeterminateLoads) {
  // Symmetric coach: each bogie carries M3 g / 2, each primary spring
  // (M3 / 4 + M1 / 2) g; deflections load / stiffness.
  const Parameters<double> p = LoadParametersFile(kManchester);
  const auto& veh = p.vehicle;
  const double primary = (veh.M[2] / 4.0 + veh.M[0] / 2.0) * p.g / veh.s[0];
  const double secondary = veh.M[2] / 2.0 * p.g / veh.s[4];
  QuantitySpec q;
  q.kind = QuantityKind::kStaticSuspensionDeflection;
  constexpr double kStaticsTolerance = 1e-9;  // relative, linear solve
  q.stage = SuspensionStage::kPrimary;
  EXPECT_NEAR(EvaluateQuantity(q, p, {50.0}, nullptr).value / primary,
              1.0,
              kStaticsTolerance);
  q.stage = SuspensionStage::kSecondary;
  EXPECT_NEAR(EvaluateQuantity(q, p, {50.0}, nullptr).value / secondary,
              1.0,
              kStaticsTolerance);
  q.stage = SuspensionStage::kTotal;
  EXPECT_NEAR(
      EvaluateQuantity(q, p, {50.0}, nullptr).value / (primary + secondary),
      1.0,
      kStaticsTolerance);
}

// Test 3 of the design issue: wheel_force_rms from the PSD integral against
// the rms of simulated records (independent phases per seed; the spread of
// the records' mean squares gives the statistical error).
TEST(WheelForceRms, EqualsTheRmsOfSimulatedRecordsWithinTheirError) {
  Parameters<double> p = LoadParametersFile(kManchester);
  p.v = 50.0;
  QuantitySpec q = Forced(QuantityKind::kWheelForceRms);
  std::array<double, 4> variance{};
  std::string why;
  ASSERT_TRUE(WheelForceVariances(q, p, &variance, &why)) << why;
  SimulateOptions o;
  o.duration = 40.0;
  o.sample_rate = 512.0;  // Nyquist 256 Hz above v / 0.5 m = 100 Hz
  // The wheels' inputs r(x0 + v t + L_j) are interpolated linearly in the
  // profile; at the default grid (v / 1024 Hz = 5 cm, 10 points per 0.5 m
  // wavelength) that loses ~3 % of the power at 100 Hz, where the wheel
  // forces have most of theirs. 5 mm makes the loss ~0.03 %.
  o.profile_dx = 0.005;
  std::vector<double> mean_square;
  constexpr int kSeeds = 8;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    IrregularitySpec spec;
    SpectrumComponent c;
    c.spectrum = q.spectrum;
    c.wavelength_min = q.wavelength_min;
    c.wavelength_max = q.wavelength_max;
    // Bins of 0.003 rad/m (0.025 Hz at 50 m/s), below the narrowest
    // resonance width 2 zeta f (carbody bounce: 0.28 Hz).
    c.harmonics = 4000;
    spec.components = {c};
    spec.seed = static_cast<uint64_t>(seed);
    const SimulationResult r = Simulate(p, kManchester, spec, "", o);
    double sum = 0.0;
    std::size_t count = 0;
    for (int i = 0; i < 4; ++i) {
      const std::vector<double>& f = r.dataset.record.contact_force[i];
      const double mean = std::accumulate(f.begin(), f.end(), 0.0) / f.size();
      for (double x : f) sum += (x - mean) * (x - mean);
      count += f.size();
    }
    mean_square.push_back(sum / count);
  }
  const double m =
      std::accumulate(mean_square.begin(), mean_square.end(), 0.0) / kSeeds;
  double spread = 0.0;
  for (double x : mean_square) spread += (x - m) * (x - m);
  const double standard_error = std::sqrt(spread / (kSeeds - 1) / kSeeds);
  const double predicted =
      (variance[0] + variance[1] + variance[2] + variance[3]) / 4.0;
  // Three standard errors of the mean square (a 99.7 % band).
  EXPECT_NEAR(m, predicted, 3.0 * standard_error)
      << "record rms " << std::sqrt(m) << " N, PSD integral "
      << std::sqrt(predicted) << " N, standard error of the mean square "
      << standard_error << " N^2";
  RecordProperty("record_rms_N", std::to_string(std::sqrt(m)));
  RecordProperty("psd_rms_N", std::to_string(std::sqrt(predicted)));
  RecordProperty("standard_error_N2", std::to_string(standard_error));
  EXPECT_GT(standard_error, 0.0);
  EXPECT_LT(standard_error, 0.1 * predicted);  // the comparison has teeth
  // The evaluated quantity is the same integral.
  const QuantityValue value = EvaluateQuantity(q, p, {50.0}, nullptr);
  ASSERT_TRUE(value.ok) << value.message;
  EXPECT_DOUBLE_EQ(value.value, std::sqrt(predicted));
}

// Test 4: no instability below the track's critical speed; a heavy
// unsprung mass above it has a finite critical speed.
TEST(CriticalSpeed, NoneBelowVcrAndFiniteAboveWithHeavyWheelsets) {
  Parameters<double> p = LoadParametersFile(kManchester);
  const double v_cr = Derive(p).v_cr;
  QuantitySpec q;
  q.kind = QuantityKind::kCriticalSpeed;
  q.band_hz = {0.0, 250.0};
  q.v_min = 0.0;
  q.v_max = 0.95 * v_cr;
  q.steps = 6;
  const QuantityValue below = EvaluateQuantity(q, p, {}, nullptr);
  ASSERT_TRUE(below.ok) << below.message;
  EXPECT_TRUE(std::isinf(below.value));
  for (double& m : p.vehicle.m) m = 6000.0;
  p.track.k = 0.05 * 2.0 * std::sqrt(p.track.s * Derive(p).rhoA);
  q.v_min = v_cr;
  q.v_max = 1.5 * v_cr;
  const QuantityValue above = EvaluateQuantity(q, p, {}, nullptr);
  ASSERT_TRUE(above.ok) << above.message;
  EXPECT_TRUE(std::isfinite(above.value));
  EXPECT_GT(above.value, v_cr);  // anomalous Doppler needs v > v_cr
  EXPECT_LT(above.value, 1.5 * v_cr);
}

}  // namespace quantities_test
}  // namespace railid
