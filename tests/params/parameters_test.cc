// SPDX-License-Identifier: MIT
// The 43-entry parameter vector and its derived quantities against the
// classical Winkler-beam values (physics-references.md sec. 1.1 table, two
// UIC60 rails: EI = 1.2831e7 N m^2, rhoA = 120.68 kg/m).
#include "railid/params/parameters.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "ceres/jet.h"

namespace railid {
namespace parameters_test {

constexpr double kTableTolerance = 5e-5;  // table values have 5-6 digits

TEST(Parameters, TableHasThePapersFortyThreeNamesInOrder) {
  const auto& table = ParameterTable();
  std::set<std::string> names;
  for (const auto& info : table) names.insert(info.name);
  EXPECT_EQ(names.size(), 43u);
  EXPECT_STREQ(table[0].name, "rho");
  EXPECT_STREQ(table[5].name, "k");
  EXPECT_STREQ(table[6].name, "l1");
  EXPECT_STREQ(table[24].name, "Theta3");
  EXPECT_STREQ(table[40].name, "sH");
  EXPECT_STREQ(table[42].name, "v");
  EXPECT_EQ(ParameterIndex("Theta3"), 24);
  EXPECT_EQ(ParameterIndex("theta3"), -1);
}

TEST(Parameters, IndexAccessReachesTheNamedField) {
  Parameters<double> p;
  ParameterByIndex(p, ParameterIndex("Theta3")) = 1.234;
  ParameterByIndex(p, ParameterIndex("s5")) = 5.5;
  ParameterByIndex(p, ParameterIndex("kH")) = 7.0;
  ParameterByIndex(p, ParameterIndex("E")) = 2.0e11;
  EXPECT_EQ(p.vehicle.Theta[2], 1.234);
  EXPECT_EQ(p.vehicle.s[4], 5.5);
  EXPECT_EQ(p.contact.kH, 7.0);
  EXPECT_EQ(p.track.E, 2.0e11);
  int count = 0;
  ForEachParameter(p, [&](int i, double&) { EXPECT_EQ(i, count++); });
  EXPECT_EQ(count, kNumParameters);
}

TEST(Parameters, CastToJetKeepsValues) {
  Parameters<double> p;
  p.v = 42.0;
  const Parameters<ceres::Jet<double, 2>> q = p.Cast<ceres::Jet<double, 2>>();
  ForEachParameter(p, [&](int i, const double& x) {
    EXPECT_EQ(
        ParameterByIndex(const_cast<Parameters<ceres::Jet<double, 2>>&>(q), i)
            .a,
        x);
  });
  EXPECT_EQ(q.g.a, 9.81);
}

struct WinklerRow {
  double s, beta, v_cr, f_cut, zeta, stiffness;
};

TEST(Parameters, DerivedQuantitiesMatchWinklerTable) {
  // s, lambda (beta), v_cr, f_cut and zeta for k = 1e5, K_static = 2 s / beta.
  const WinklerRow rows[] = {{5e7, 0.99349, 647.9, 102.4, 0.644, 1.0066e8},
                             {1e8, 1.18146, 770.5, 144.9, 0.455, 1.6928e8},
                             {2e8, 1.40500, 916.3, 204.9, 0.322, 2.8470e8}};
  for (const WinklerRow& row : rows) {
    Parameters<double> p;
    p.track.A = 120.68 / p.track.rho;  // the table's rhoA
    p.track.s = row.s;
    p.track.k = 1e5;
    const DerivedQuantities<double> d = Derive(p);
    EXPECT_NEAR(d.EI, 1.2831e7, 1e-9 * 1.2831e7);
    EXPECT_NEAR(d.beta, row.beta, kTableTolerance * row.beta);
    EXPECT_NEAR(d.v_cr, row.v_cr, 0.05);
    EXPECT_NEAR(d.f_cut_hz, row.f_cut, 0.05);
    EXPECT_NEAR(d.zeta, row.zeta, 5e-4);
    EXPECT_NEAR(d.static_track_stiffness, row.stiffness, 1e-4 * row.stiffness);
    EXPECT_NEAR(d.decay_rate, 1e5 / (2 * 120.68), 1e-9);
  }
}

TEST(Parameters, ContactOffsetsOfTheManchesterCoach) {
  // Paper sec. 2.1: L1 = l5 + (l1 + l2)/2, ..., L4 = -l6 - (l3 + l4)/2.
  const DerivedQuantities<double> d = Derive(Parameters<double>());
  EXPECT_DOUBLE_EQ(d.L[0], 10.78);
  EXPECT_DOUBLE_EQ(d.L[1], 8.22);
  EXPECT_DOUBLE_EQ(d.L[2], -8.22);
  EXPECT_DOUBLE_EQ(d.L[3], -10.78);
  EXPECT_DOUBLE_EQ(d.bogie_x[0], 9.5);
  EXPECT_DOUBLE_EQ(d.bogie_x[1], -9.5);
  EXPECT_NEAR(d.total_mass, 32000 + 2 * 2615 + 4 * 1813, 1e-9);
}

}  // namespace parameters_test
}  // namespace railid
