// SPDX-License-Identifier: MIT
// The static-output document (io/static_json): layout, units and values, and
// that no non-finite number ever reaches it. Needs no solver to test.
#include "railid/io/static_json.h"

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "railid/core/check.h"
#include "railid/io/params_json.h"
#include "railid/params/parameters.h"

namespace railid {
namespace static_json_test {

const std::string kManchester = std::string(RAILID_SOURCE_DIR) +
                                "/datasets/params/manchester_ballasted.json";

StaticSolution<double> FakeSolution() {
  StaticSolution<double> sol;
  sol.contact_force = {1e5, 1.1e5, 1.2e5, 1.3e5};
  sol.rail_deflection = {1e-3, 2e-3, 3e-3, 4e-3};
  sol.wheelset_displacement = {1.1e-3, 2.1e-3, 3.1e-3, 4.1e-3};
  sol.body_points = {1, 2, 3, 4, 5, 6};
  sol.bogie_z0 = {0.1, 0.2};
  sol.bogie_psi = {1e-6, -1e-6};
  sol.carbody_z0 = 0.3;
  sol.carbody_psi = 2e-7;
  return sol;
}

TEST(StaticSolutionToJson, LayoutUnitsAndValues) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  const nlohmann::ordered_json out = StaticSolutionToJson(FakeSolution(), p);
  EXPECT_EQ(out["format"], "railid-static/1");
  EXPECT_EQ(out["contact_force"][3], 1.3e5);
  EXPECT_EQ(out["body_points"].size(), 6u);
  EXPECT_EQ(out["bogie"]["psi"][1], -1e-6);
  EXPECT_EQ(out["carbody"]["psi"], 2e-7);
  EXPECT_EQ(out["total_weight"], Derive(p).total_weight);
  EXPECT_EQ(out["derived"]["L"][0], 9.5 + 1.28);
  EXPECT_EQ(out["derived"]["v_cr"], Derive(p).v_cr);
  // Every data key has a unit, in the same shape.
  for (const auto& item : out.items()) {
    if (item.key() == "format" || item.key() == "units") continue;
    EXPECT_TRUE(out["units"].contains(item.key())) << item.key();
  }
  for (const auto& item : out["derived"].items()) {
    EXPECT_TRUE(out["units"]["derived"].contains(item.key())) << item.key();
  }
}

TEST(StaticSolutionToJson, NonFiniteIsAnInternalErrorNeverNull) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  StaticSolution<double> sol = FakeSolution();
  sol.rail_deflection[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(StaticSolutionToJson(sol, p), InternalError);
  sol = FakeSolution();
  sol.carbody_psi = std::numeric_limits<double>::infinity();
  EXPECT_THROW(StaticSolutionToJson(sol, p), InternalError);
}

}  // namespace static_json_test
}  // namespace railid
