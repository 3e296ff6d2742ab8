// SPDX-License-Identifier: MIT
// The discretisation rules of the FE engine: elements per shortest
// wavelength, the Newmark period error, elements dividing the sleeper
// spacing.
#include "railid/fe/fe_options.h"

#include <gtest/gtest.h>

#include <cmath>

#include "railid/fe/fe_track.h"

namespace railid {
namespace fe_options_test {

TEST(MeshRule, TenElementsPerShortestBendingWavelength) {
  Parameters<double> p;
  p.v = 0.0;
  // Free bending waves above cut-on: kappa^4 = (rhoA w^2 - s) / EI.
  const double EI = p.track.E * p.track.I, rhoA = p.track.rho * p.track.A;
  const double w = 2 * M_PI * 1000.0;
  const double kappa = std::pow((rhoA * w * w - p.track.s) / EI, 0.25);
  const double lambda = ShortestBendingWavelength(p.track, p.track.s, 0, 1000);
  // The evanescent pair has |lambda| = ((rhoA w^2 + s)/EI)^(1/4) (shorter).
  EXPECT_NEAR(lambda,
              2 * M_PI / std::pow((rhoA * w * w + p.track.s) / EI, 0.25),
              0.01 * lambda);
  EXPECT_LT(lambda, 2 * M_PI / kappa);
  FeOptions o;
  o.sample_rate = 2000.0;
  const FeDiscretisation d = PlanFeDiscretisation(p, ContinuousSupport(p), o);
  EXPECT_NEAR(d.element_size, lambda / 10, 1e-12);
  // Period error (w dt)^2 / 12 <= 1e-3 at f_max = f_s / 2.
  const double wdt = 2 * M_PI * 1000.0 * d.time_step;
  EXPECT_LE(wdt * wdt / 12, 1e-3);
  EXPECT_EQ(d.substeps % 2, 0);  // multiple of the input oversampling
  // Discrete: elements divide the sleeper spacing.
  const FeDiscretisation dd = PlanFeDiscretisation(p, DiscreteSupport(), o);
  EXPECT_NEAR(dd.element_size * dd.elements_per_cell, 0.6, 1e-12);
}

}  // namespace fe_options_test
}  // namespace railid
