// SPDX-License-Identifier: MIT
// The FE engine honours a profile's declared interpolation
// (SimulateFe(SampledProfile)): a 700 Hz harmonic sampled at dx = v / f_s
// and read band-limited gives the record of the closed-form harmonic; read
// linearly, the response at 700 Hz is low by the gain sinc^2(kappa dx / 2)
// of linear interpolation (Oppenheim & Schafer, Discrete-Time Signal
// Processing, sec. 4.6.3).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>

#include "railid/fe/fe_record.h"
#include "railid/io/params_json.h"
#include "railid/irregularity/band_limited_profile.h"
#include "railid/response/record.h"

namespace railid {
namespace fe_band_limited_test {

// Least-squares Re{A e^{i 2 pi f t}} + a over the record: |A|.
double Amplitude(const std::vector<double>& x, double fs, double f) {
  Eigen::MatrixXd B(x.size(), 3);
  Eigen::VectorXd y(x.size());
  for (std::size_t n = 0; n < x.size(); ++n) {
    B(n, 0) = 1.0;
    B(n, 1) = std::cos(2 * M_PI * f * n / fs);
    B(n, 2) = std::sin(2 * M_PI * f * n / fs);
    y(n) = x[n];
  }
  const Eigen::Vector3d c = B.colPivHouseholderQr().solve(y);
  return std::hypot(c(1), c(2));
}

TEST(SimulateFe, HonoursTheProfilesInterpolation) {
  const Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  const double f = 700.0, a = 1e-5, phi = 0.3;
  const double kappa = 2 * M_PI * f / p.v;
  FeOptions o;
  o.max_frequency = 1024.0;
  o.sample_rate = 2048.0;
  o.samples = 205;
  o.lead_in = 0.3;
  const double x0 = 3.0, dx = p.v / o.sample_rate;
  const double margin = BandLimitedMargin(kProfilePassFraction) * dx + 1.0;
  const std::array<double, 2> span = FeIrregularitySpan(p, x0, o, o.lead_in);
  SampledProfile band{
      span[0] - margin, dx, {}, ProfileInterpolation::kBandLimited};
  const auto n =
      static_cast<std::size_t>((span[1] - span[0] + 2 * margin) / dx) + 1;
  for (std::size_t j = 0; j < n; ++j)
    band.values.push_back(a * std::cos(kappa * (band.x_start + j * dx) + phi));
  SampledProfile linear = band;
  linear.interpolation = ProfileInterpolation::kLinear;
  const FeSupport support = ContinuousSupport(p);
  const FeRecord exact = SimulateFe(
      p,
      support,
      [&](double x) { return a * std::cos(kappa * x + phi); },
      x0,
      o);
  const FeRecord from_band = SimulateFe(p, support, band, x0, o);
  const FeRecord from_linear = SimulateFe(p, support, linear, x0, o);
  const double z = kappa * dx / 2.0;
  const double sinc2 = std::pow(std::sin(z) / z, 2);
  std::array<std::vector<double>, 4> diff = from_band.dynamic_force;
  for (int i = 0; i < 4; ++i)
    for (std::size_t n = 0; n < diff[i].size(); ++n)
      diff[i][n] -= exact.dynamic_force[i][n];
  const double band_error = RecordRms(diff) / RecordRms(exact.dynamic_force);
  EXPECT_LT(band_error, 1e-6);
  for (int i = 0; i < 4; ++i) {
    const double ratio =
        Amplitude(from_linear.dynamic_force[i], o.sample_rate, f) /
        Amplitude(exact.dynamic_force[i], o.sample_rate, f);
    std::printf(
        "wheel %d: linear / exact %.4f (sinc^2 %.4f), band-limited "
        "off by %.2g of the rms\n",
        i + 1,
        ratio,
        sinc2,
        band_error);
    // 3 % of the gain: the 0.1 s record after a 0.3 s lead-in still carries
    // some of the start-up transient (measured 0.664-0.681), against the
    // 33 % the gain takes off.
    EXPECT_NEAR(ratio, sinc2, 0.02) << "wheel " << i + 1;
  }
}

}  // namespace fe_band_limited_test
}  // namespace railid
