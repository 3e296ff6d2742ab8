// SPDX-License-Identifier: MIT
// Record synthesis against references it does not share code with: the
// exact steady-state response to a harmonic (ComputeFrequencyResponse, one
// LU per frequency, no FFT, no table), central differences for dH/df, and
// the PSD relation S_F = |H|^2 S_r of linear systems for a random profile.
#include "railid/response/record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <unsupported/Eigen/FFT>

#include "railid/io/params_json.h"
#include "railid/irregularity/irregularity.h"
#include "railid/irregularity/spectra.h"
#include "railid/response/frf.h"

namespace railid {
namespace record_test {

constexpr double kHarmonicTolerance = 1e-6;  // relative to |H_i| (issue)
constexpr double kTableTolerance =
    2e-8;  // interpolated vs exact H (1e-8 asked)

Parameters<double> Manchester() {
  return LoadParametersFile(RAILID_SOURCE_DIR
                            "/datasets/params/manchester_ballasted.json");
}

TEST(RequiredLeadIn, IsSetByTheLeastDampedModeOfTheCoupledSpectrum) {
  const LeadIn lead = RequiredLeadIn(Manchester(), 1e-8);
  ASSERT_TRUE(lead.stable);
  EXPECT_TRUE(lead.certified);
  // Carbody bounce ~1.08 Hz with zeta ~0.13 (reference table): decay rate
  // zeta omega ~ 0.9 1/s, so ln(1e8) / 0.9 ~ 20 s.
  EXPECT_NEAR(lead.decay_rate, 0.134 * 2 * M_PI * 1.079, 0.15);
  EXPECT_NEAR(lead.seconds, std::log(1e8) / lead.decay_rate, 1e-9);
  EXPECT_NE(lead.limited_by.find("carbody"), std::string::npos)
      << lead.limited_by;
}

// Record of r(x) = a cos(kappa x + phi) against Re{a e^{i phi} H_i e^{i Omega
// t} e^{i kappa x0}} at every sample, from the first one on (no transient).
void ExpectHarmonicRecord(const Parameters<double>& p,
                          double f,
                          int oversampling) {
  const CoupledModel model = BuildCoupledModel(p);
  const double a = 1.3e-3, phi = 0.4, x0 = 17.25;
  const double kappa = 2 * M_PI * f / p.v;
  SynthesisOptions options;
  options.sample_rate = 2048.0;
  options.samples = 4096;
  options.oversampling = oversampling;
  options.lead_in = RequiredLeadIn(p, 1e-8).seconds;
  const SynthesizedRecord rec = SynthesizeRecord(
      model,
      [&](double x) { return a * std::cos(kappa * x + phi); },
      x0,
      options);
  const FrequencyResponse exact = ComputeFrequencyResponse(model, f);
  ASSERT_TRUE(exact.ok);
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> amplitude =
        a * std::exp(std::complex<double>(0, phi + kappa * x0)) *
        exact.contact_force[i];
    double worst = 0.0;
    for (std::size_t n = 0; n < options.samples; ++n) {
      const double t = n / options.sample_rate;
      const double expected =
          (amplitude * std::exp(std::complex<double>(0, 2 * M_PI * f * t)))
              .real();
      worst = std::max(worst, std::abs(rec.dynamic_force[i][n] - expected));
      ASSERT_EQ(rec.contact_force[i][n],
                rec.static_force[i] + rec.dynamic_force[i][n]);
    }
    EXPECT_LT(worst, kHarmonicTolerance * std::abs(amplitude))
        << "wheel " << i + 1 << " at " << f << " Hz";
  }
}

TEST(SynthesizeRecord, HarmonicIrregularityGivesTheExactSteadyState) {
  const Parameters<double> p = Manchester();
  // Off the FFT bins on purpose; P2 band, body band and P1 band.
  for (double f : {3.0137, 45.0913, 700.377}) ExpectHarmonicRecord(p, f, 2);
}

TEST(SynthesizeRecord, HarmonicIsExactWithoutOversampling) {
  ExpectHarmonicRecord(Manchester(), 12.345, 1);
}

TEST(SynthesizeRecord, NothingAliasesIntoTheRecord) {
  // A harmonic above the record's Nyquist frequency (1500 Hz at 2048 Hz,
  // internal rate 4096 Hz) must not appear in the record at its alias
  // frequency 548 Hz: the anti-aliasing taper is zero above f_s/2.
  const Parameters<double> p = Manchester();
  const CoupledModel model = BuildCoupledModel(p);
  const double f = 1500.0, a = 1e-5;
  const double kappa = 2 * M_PI * f / p.v;
  SynthesisOptions options;
  options.samples = 2048;
  options.lead_in = RequiredLeadIn(p, 1e-8).seconds;
  const SynthesizedRecord rec = SynthesizeRecord(
      model, [&](double x) { return a * std::cos(kappa * x); }, 0.0, options);
  const double unfiltered =
      a * std::abs(ComputeFrequencyResponse(model, f).contact_force[0]);
  for (int i = 0; i < 4; ++i) {
    double worst = 0.0;
    for (double x : rec.dynamic_force[i]) worst = std::max(worst, std::abs(x));
    EXPECT_LT(worst, 1e-6 * unfiltered) << "wheel " << i + 1;
  }
}

TEST(SynthesizeRecord, StaticForcesSumToTheWeight) {
  const Parameters<double> p = Manchester();
  SynthesisOptions options;
  options.samples = 16;
  options.lead_in = 1.0;
  const SynthesizedRecord rec = SynthesizeRecord(
      BuildCoupledModel(p), [](double) { return 0.0; }, 0.0, options);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    sum += rec.static_force[i];
    for (double x : rec.dynamic_force[i]) EXPECT_EQ(x, 0.0);
  }
  EXPECT_NEAR(sum, Derive(p).total_mass * p.g, 1e-9 * sum);
}

TEST(SynthesizeRecord, ReadsTheIrregularityOnlyInsideItsSpan) {
  const Parameters<double> p = Manchester();
  const CoupledModel model = BuildCoupledModel(p);
  SynthesisOptions options;
  options.samples = 2049;
  options.lead_in = 3.0;
  const auto span = IrregularitySpan(model, 5.0, options);
  EXPECT_DOUBLE_EQ(span[0], 5.0 + model.L[3] - p.v * 3.0);
  // The end: the leading wheel at the last sample (the forces are causal).
  EXPECT_DOUBLE_EQ(span[1], 5.0 + p.v * 1.0 + model.L[0]);
  const auto read = [&](const SynthesisOptions& o) {
    std::array<double, 2> range = {1e300, -1e300};
    SynthesizeRecord(
        model,
        [&](double x) {
          range[0] = std::min(range[0], x);
          range[1] = std::max(range[1], x);
          return 0.0;
        },
        5.0,
        o);
    return range;
  };
  // Uncovered, the window reads on through its lead-out (under 0.3 s) ...
  const std::array<double, 2> open = read(options);
  EXPECT_DOUBLE_EQ(open[0], span[0]);
  EXPECT_NEAR(open[1],
              span[1] + p.v * SynthesisLeadOut(2048.0, 2),
              1e-9 * std::abs(span[1]));
  EXPECT_LT(SynthesisLeadOut(2048.0, 2), 0.3);
  // ... and never past coverage_end.
  options.coverage_end = span[1];
  const std::array<double, 2> held = read(options);
  EXPECT_DOUBLE_EQ(held[0], span[0]);
  EXPECT_EQ(held[1], span[1]);
}

// One-sided Welch PSD [N^2/Hz]: Hann segments of `segment` samples, 50 %
// overlap, bins k = 0..segment/2 at k fs / segment. Written here, not taken
// from the library, so that the test does not share code with it.
std::vector<double> Welch(const std::vector<double>& x,
                          double fs,
                          std::size_t segment,
                          int* segments) {
  std::vector<double> window(segment);
  double power = 0.0;
  for (std::size_t n = 0; n < segment; ++n) {
    window[n] = 0.5 - 0.5 * std::cos(2 * M_PI * n / segment);
    power += window[n] * window[n];
  }
  std::vector<double> psd(segment / 2 + 1, 0.0);
  *segments = 0;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  std::vector<double> block(segment);
  for (std::size_t start = 0; start + segment <= x.size();
       start += segment / 2) {
    double mean = 0.0;
    for (std::size_t n = 0; n < segment; ++n) mean += x[start + n];
    mean /= segment;
    for (std::size_t n = 0; n < segment; ++n)
      block[n] = (x[start + n] - mean) * window[n];
    fft.fwd(spectrum, block);
    for (std::size_t k = 0; k < psd.size(); ++k) {
      const double scale = (k == 0 || 2 * k == segment) ? 1.0 : 2.0;
      psd[k] += scale * std::norm(spectrum[k]) / (fs * power);
    }
    ++*segments;
  }
  for (double& value : psd) value /= *segments;
  return psd;
}

TEST(SynthesizeRecord, RandomRecordPsdIsTransferSquaredTimesIrregularityPsd) {
  // S_F,i(f) = |H_i(f)|^2 S_t(f), S_t(f) = S_Omega(2 pi f / v) 2 pi / v, for a
  // German high-disturbance profile over 0.08-30 m (2-500 Hz at 50 m/s are
  // inside it) sampled every 4 mm.
  const Parameters<double> p = Manchester();
  const CoupledModel model = BuildCoupledModel(p);
  const double v = p.v;
  SynthesisOptions options;
  options.sample_rate = 2048.0;
  options.samples = 40 * 2048;
  options.lead_in = 20.0;
  const double x0 = v * options.lead_in - model.L[3] + 1.0;
  const auto span = IrregularitySpan(model, x0, options);
  SampledProfile profile;
  profile.dx = 0.004;
  const std::size_t n =
      static_cast<std::size_t>(std::ceil(span[1] / profile.dx)) + 2;
  const double wl_min = 0.08, wl_max = 30.0;
  profile.values = GenerateProfile(IrregularitySpectrum::kGermanHigh,
                                   wl_min,
                                   wl_max,
                                   profile.dx,
                                   n,
                                   3,
                                   1000);
  options.coverage_end = profile.x_end();
  const SynthesizedRecord rec = SynthesizeRecord(
      model,
      [&](double x) { return EvaluateProfile(profile, x); },
      x0,
      options);
  const std::size_t segment = 4096;  // 2 s, 0.5 Hz bins
  const double df = options.sample_rate / segment;
  const double bands[][2] = {{2, 10},
                             {10, 20},
                             {20, 40},
                             {40, 60},
                             {60, 100},
                             {100, 150},
                             {150, 250},
                             {250, 350},
                             {350, 500}};
  // Linear interpolation of the 4 mm grid attenuates 0.1 m waves (500 Hz)
  // by sinc^2(pi dx / lambda)^2 ~ 1 - 1 % in power: allowed as a bias.
  constexpr double kInterpolationBias = 0.015;
  for (int i = 0; i < 4; ++i) {
    int segments = 0;
    const std::vector<double> psd =
        Welch(rec.dynamic_force[i], options.sample_rate, segment, &segments);
    for (const auto& band : bands) {
      double measured = 0.0, expected = 0.0;
      int bins = 0;
      for (std::size_t k = 1; k < psd.size(); ++k) {
        const double f = k * df;
        if (f < band[0] || f >= band[1]) continue;
        measured += psd[k] * df;
        const double H =
            std::abs(ComputeFrequencyResponse(model, f).contact_force[i]);
        const double omega = 2 * M_PI * f / v;
        expected += H * H *
                    IrregularityPsd(IrregularitySpectrum::kGermanHigh, omega) *
                    2 * M_PI / v * df;
        ++bins;
      }
      // Welch with Hann and 50 % overlap: ~1.9 K equivalent averages per
      // bin (K segments), pooled over the band's bins; 3 sigma.
      const double confidence = 3.0 / std::sqrt(1.9 * segments * bins);
      EXPECT_NEAR(measured / expected, 1.0, confidence + kInterpolationBias)
          << "wheel " << i + 1 << ", " << band[0] << "-" << band[1] << " Hz ("
          << bins << " bins, " << segments << " segments)";
    }
  }
}

TEST(AddGaussianNoise, IsSeededAndHasTheRequestedDeviation) {
  std::array<std::vector<double>, 4> a, b;
  for (int i = 0; i < 4; ++i) a[i].assign(50000, 0.0);
  b = a;
  AddGaussianNoise(2.5, 11, &a);
  AddGaussianNoise(2.5, 11, &b);
  EXPECT_EQ(a, b);
  double mean = 0.0;
  for (const auto& c : a)
    for (double x : c) mean += x;
  mean /= 200000.0;
  const double rms = RecordRms(a);
  // 200000 samples: std errors 2.5/sqrt(n) = 0.0056 (mean), 2.5/sqrt(2n)
  // = 0.004 (rms); 5 sigma bounds.
  EXPECT_NEAR(mean, 0.0, 0.028);
  EXPECT_NEAR(rms, 2.5, 0.02);
  AddGaussianNoise(2.5, 12, &b);
  EXPECT_NE(a, b);
}

TEST(FastFftSize, IsTheSmallestFiveSmoothMultipleOfFour) {
  EXPECT_EQ(FastFftSize(1), 4u);
  EXPECT_EQ(FastFftSize(5), 8u);
  EXPECT_EQ(FastFftSize(13), 16u);
  EXPECT_EQ(FastFftSize(17), 20u);          // 2^2 * 5
  EXPECT_EQ(FastFftSize(100001), 102400u);  // 2^12 * 5^2
}

}  // namespace record_test
}  // namespace railid
