// SPDX-License-Identifier: MIT
// Records of the finite-element engine against the exact engine (issue 5,
// items 3, 4 and 6): steady-state harmonic responses against H_i(Omega) of
// ComputeFrequencyResponse, a random record (German low + rail roughness)
// against SynthesizeRecord, and convergence under halving h and dt.
#include "railid/fe/fe_record.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "railid/io/params_json.h"
#include "railid/irregularity/irregularity.h"
#include "railid/response/frf.h"
#include "railid/response/record.h"

namespace railid {
namespace fe_record_test {

Parameters<double> Manchester() {
  return LoadParametersFile(RAILID_SOURCE_DIR
                            "/datasets/params/manchester_ballasted.json");
}

// Least-squares a + Re{A e^{i 2 pi f t}} over the record: A.
std::complex<double> FitHarmonic(const std::vector<double>& x,
                                 double fs,
                                 double f) {
  Eigen::MatrixXd B(x.size(), 3);
  Eigen::VectorXd y(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) {
    const double t = n / fs;
    B(n, 0) = 1.0;
    B(n, 1) = std::cos(2 * M_PI * f * t);
    B(n, 2) = -std::sin(2 * M_PI * f * t);
    y(n) = x[n];
  }
  const Eigen::Vector3d c = B.colPivHouseholderQr().solve(y);
  return {c(1), c(2)};
}

struct HarmonicCase {
  double f;         // [Hz]
  double f_max;     // FE band [Hz]
  double lead_in;   // [s]: body modes decay at ~0.9 1/s
  double duration;  // [s]
};

// Item 3: body modes (1.5, 7.1, 11.4 Hz), P2 (45 Hz), P1 band (700 Hz,
// 1000 Hz): amplitude within 1 %, phase within 1 degree, every wheel.
TEST(SimulateFe, HarmonicIrregularityGivesTheExactSteadyState) {
  const Parameters<double> p = Manchester();
  const CoupledModel model = BuildCoupledModel(p);
  double worst_amplitude = 0.0, worst_phase = 0.0;
  std::string worst_case;
  for (const HarmonicCase& c :
       std::vector<HarmonicCase>{{1.5, 60, 9.0, 4.0},
                                 {7.1, 60, 4.0, 1.0},
                                 {11.4, 60, 4.0, 1.0},
                                 {45.0, 150, 1.2, 0.4},
                                 {700.0, 1024, 0.3, 0.1},
                                 {1000.0, 1500, 0.3, 0.1}}) {
    const double a = 1e-4 * std::min(1.0, 10.0 / c.f), phi = 0.3;
    const double kappa = 2 * M_PI * c.f / p.v;
    FeOptions o;
    o.max_frequency = c.f_max;
    o.sample_rate = 2.0 * c.f_max;
    o.samples = static_cast<std::size_t>(c.duration * o.sample_rate);
    o.lead_in = c.lead_in;
    o.anti_aliasing = false;
    o.irregularity_oversampling = 0;
    const double x0 = 3.0;
    const FeRecord rec = SimulateFe(
        p,
        ContinuousSupport(p),
        [&](double x) { return a * std::cos(kappa * x + phi); },
        x0,
        o);
    const FrequencyResponse exact = ComputeFrequencyResponse(model, c.f);
    ASSERT_TRUE(exact.ok);
    for (int i = 0; i < 4; ++i) {
      const std::complex<double> expected =
          a * std::exp(std::complex<double>(0, phi + kappa * x0)) *
          exact.contact_force[i];
      const std::complex<double> fe =
          FitHarmonic(rec.dynamic_force[i], o.sample_rate, c.f);
      const double amplitude = std::abs(std::abs(fe) / std::abs(expected) - 1);
      const double phase = std::abs(std::arg(fe / expected)) * 180 / M_PI;
      EXPECT_LT(amplitude, 0.01) << c.f << " Hz, wheel " << i + 1;
      EXPECT_LT(phase, 1.0) << c.f << " Hz, wheel " << i + 1;
      if (amplitude > worst_amplitude)
        worst_case = std::to_string(c.f) + " Hz wheel " + std::to_string(i + 1);
      worst_amplitude = std::max(worst_amplitude, amplitude);
      worst_phase = std::max(worst_phase, phase);
    }
  }
  RecordProperty("amplitude", std::to_string(worst_amplitude));
  RecordProperty("amplitude_case", worst_case);
  RecordProperty("phase_deg", std::to_string(worst_phase));
}

// German low (0.5-80 m) + rail roughness on the grid of `identify
// simulate` (dx = v / (2 f_s)), sampled around x0.
SampledProfile RandomProfile(const Parameters<double>& p,
                             double fs,
                             double from,
                             double to) {
  IrregularitySpec spec;
  spec.seed = 7;
  SpectrumComponent low;
  low.spectrum = IrregularitySpectrum::kGermanLow;
  low.harmonics = 4000;
  spec.components.push_back(low);
  SpectrumComponent rough;
  rough.spectrum = IrregularitySpectrum::kRailRoughness;
  DefaultWavelengthBand(
      rough.spectrum, &rough.wavelength_min, &rough.wavelength_max);
  const double dx = p.v / (2 * fs);
  rough.wavelength_min = std::max(rough.wavelength_min, 2.0001 * dx);
  rough.harmonics = 8000;
  spec.components.push_back(rough);
  const double lo = std::floor(from / dx) * dx;
  return SampleIrregularity(
      spec, lo, dx, static_cast<std::size_t>((to - lo) / dx) + 2);
}

double Rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s / x.size());
}

// Item 4: rms(FE - exact) <= 2 % of the exact dynamic rms per wheel, the FE
// run with its own static start and lead-in (FeLeadIn, 1e-3).
TEST(SimulateFe, RandomRecordMatchesTheExactEngine) {
  const Parameters<double> p = Manchester();
  const CoupledModel model = BuildCoupledModel(p);
  const LeadIn lead = RequiredLeadIn(p, 1e-8);
  SynthesisOptions so;
  so.sample_rate = 1024.0;
  so.samples = 1024;
  so.lead_in = lead.seconds;
  const double x0 = 2000.0;
  FeOptions o;
  o.sample_rate = so.sample_rate;
  o.samples = so.samples;
  o.lead_in = FeLeadIn(o, lead.decay_rate);
  const std::array<double, 2> span = IrregularitySpan(model, x0, so);
  const std::array<double, 2> fe_span = FeIrregularitySpan(p, x0, o, o.lead_in);
  const SampledProfile profile =
      RandomProfile(p, so.sample_rate, span[0], std::max(span[1], fe_span[1]));
  const auto r = [&](double x) { return EvaluateProfile(profile, x); };
  so.coverage_end = profile.x_end();
  const SynthesizedRecord exact = SynthesizeRecord(model, r, x0, so);
  const FeRecord fe = SimulateFe(p, ContinuousSupport(p), r, x0, o);
  for (int i = 0; i < 4; ++i) {
    std::vector<double> d(o.samples);
    for (std::size_t n = 0; n < o.samples; ++n)
      d[n] = fe.dynamic_force[i][n] - exact.dynamic_force[i][n];
    const double rel = Rms(d) / Rms(exact.dynamic_force[i]);
    EXPECT_LT(rel, 0.02) << "wheel " << i + 1;
    RecordProperty("wheel" + std::to_string(i + 1), std::to_string(rel));
  }
}

// Item 6: halving the element size and the time step changes the wheel
// force rms by less than 0.1 %.
TEST(SimulateFe, HalvingElementAndTimeStepChangesTheForceRmsBelowOnePermille) {
  const Parameters<double> p = Manchester();
  FeOptions o;
  o.sample_rate = 1024.0;
  o.samples = 512;
  o.lead_in = 1.0;
  const double x0 = 100.0;
  const SampledProfile profile = RandomProfile(p, o.sample_rate, 0.0, 200.0);
  const auto r = [&](double x) { return EvaluateProfile(profile, x); };
  const FeRecord base = SimulateFe(p, ContinuousSupport(p), r, x0, o);
  o.element_size = base.discretisation.element_size / 2;
  o.substeps = 2 * base.discretisation.substeps;
  const FeRecord fine = SimulateFe(p, ContinuousSupport(p), r, x0, o);
  ASSERT_NEAR(
      fine.discretisation.time_step, base.discretisation.time_step / 2, 1e-15);
  for (int i = 0; i < 4; ++i) {
    const double change =
        std::abs(Rms(fine.dynamic_force[i]) / Rms(base.dynamic_force[i]) - 1);
    EXPECT_LT(change, 1e-3) << "wheel " << i + 1;
    RecordProperty("wheel" + std::to_string(i + 1), std::to_string(change));
  }
}

}  // namespace fe_record_test
}  // namespace railid
