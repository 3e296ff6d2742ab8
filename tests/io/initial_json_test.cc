// SPDX-License-Identifier: MIT
// Initial-condition files (railid-initial/1).
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include "railid/io/initial_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "testing/test_util.h"

namespace railid {
namespace initial_json_test {

using ::testing::HasSubstr;

TEST(InitialConditions, ReadsNamedCoordinatesAndDefaultsToZero) {
  const InitialConditions ic = InitialConditionsFromJson(
      nlohmann::json::parse(R"({"format": "railid-initial/1",
        "displacement": {"Z2": 0.001, "psi3": -2e-4}, "velocity": {"z01": 0.5}})"),
      "ic.json");
  EXPECT_EQ(ic.displacement(kWheelset2), 0.001);
  EXPECT_EQ(ic.displacement(kCarbodyPsi), -2e-4);
  EXPECT_EQ(ic.velocity(kBogie1Z), 0.5);
  EXPECT_EQ(ic.displacement(kWheelset1), 0.0);
  EXPECT_EQ(ic.velocity(kCarbodyZ), 0.0);
}

TEST(InitialConditions, RejectsUnknownCoordinatesWrongFormatAndNonNumbers) {
  auto error = [](const char* text) {
    return testing::CatchInputError([&] {
      InitialConditionsFromJson(nlohmann::json::parse(text), "ic.json");
    });
  };
  InputError e =
      error(R"({"format": "railid-initial/1", "velocity": {"Z7": 1}})");
  EXPECT_EQ(e.where(), "/velocity");
  EXPECT_THAT(e.what(), HasSubstr("Z7"));
  e = error(R"({"displacement": {}})");
  EXPECT_THAT(e.what(), HasSubstr("format"));
  e = error(R"({"format": "railid-modes/1"})");
  EXPECT_EQ(e.where(), "/format");
  e = error(
      R"({"format": "railid-initial/1", "displacement": {"psi2": null}})");
  EXPECT_EQ(e.where(), "/displacement/psi2");
  EXPECT_THAT(e.what(), HasSubstr("rad"));
  e = error(R"({"format": "railid-initial/1", "extra": 1})");
  EXPECT_THAT(e.what(), HasSubstr("extra"));
}

}  // namespace initial_json_test
}  // namespace railid
