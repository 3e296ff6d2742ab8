// SPDX-License-Identifier: MIT
// The residual's Jacobian with respect to v and dx_irregularity for a
// profile read band-limited (TransformBandLimitedInputs: dr_j/dv = t r'(x),
// dr_j/ddx = -r'(x) from the chirp-z derivative): equal to central
// differences. The band-limited interpolant is smooth, so the differences
// converge (unlike the linear one's, registration_test.cc).
#include <gtest/gtest.h>

#include <cmath>

#include "railid/identification/free_parameters.h"
#include "railid/identification/record_residual.h"
#include "railid/io/dataset_json.h"

namespace railid {
namespace {

TEST(BandLimitedResidual, SpeedAndOffsetJacobianMatchesCentralDifferences) {
  Dataset d = LoadDatasetFile(
      RAILID_SOURCE_DIR
      "/datasets/synthetic/manchester_ballasted_german_high_60ms_noise2.json");
  for (auto& c : d.record.contact_force)
    c.resize(static_cast<std::size_t>(1.0 * d.record.sample_rate));
  d.irregularity->interpolation = ProfileInterpolation::kBandLimited;
  const std::vector<FreeParameter> free = MakeFreeParameters(
      {"s", "v", kProfileOffsetName}, {}, d.params, "", "free");
  const RecordResidual residual(d, free, ResidualOptions());
  std::vector<double> u = {free[0].Normalised(d.params.track.s),
                           free[1].Normalised(60.0137),
                           free[2].Normalised(0.00437)};
  const int m = residual.num_residuals(), n = 3;
  std::vector<double> e(m), J(m * n), plus(m), minus(m);
  ASSERT_TRUE(residual.Evaluate(u.data(), e.data(), J.data()));
  const double h = 1e-6;
  for (int c = 1; c < n; ++c) {
    std::vector<double> up = u, um = u;
    up[c] += h;
    um[c] -= h;
    ASSERT_TRUE(residual.Evaluate(up.data(), plus.data(), nullptr));
    ASSERT_TRUE(residual.Evaluate(um.data(), minus.data(), nullptr));
    double diff = 0.0, norm = 0.0;
    for (int r = 0; r < m; ++r) {
      const double fd = (plus[r] - minus[r]) / (2.0 * h);
      diff += (fd - J[r * n + c]) * (fd - J[r * n + c]);
      norm += fd * fd;
    }
    ASSERT_GT(norm, 0.0) << free[c].name;
    EXPECT_LT(std::sqrt(diff / norm), 1e-6) << free[c].name;
    RecordProperty(free[c].name, std::to_string(std::sqrt(diff / norm)));
  }
}

}  // namespace
}  // namespace railid
