// SPDX-License-Identifier: MIT
// Parameter-set files: the shipped datasets load, the writer round-trips
// exactly, and every class of bad input is rejected at the right JSON pointer
// with the value and the unit.

// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build many json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include "railid/io/params_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "testing/test_util.h"

namespace railid {
namespace params_json_test {

using nlohmann::json;
using ::railid::testing::CatchInputError;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kParamsDir =
    std::string(RAILID_SOURCE_DIR) + "/datasets/params";
const std::string kManchester = kParamsDir + "/manchester_ballasted.json";

json Manchester() { return ParseJsonFile(kManchester); }

// The InputError for the Manchester set with `pointer` set to `value`.
InputError ErrorWith(const std::string& pointer, const json& value) {
  json j = Manchester();
  j[json::json_pointer(pointer)] = value;
  return CatchInputError([&] { ParametersFromJson(j, "bad.json"); });
}

TEST(LoadParametersFile, LoadsEveryShippedParameterSet) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kParamsDir)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const Parameters<double> p = LoadParametersFile(entry.path().string());
    const DerivedQuantities<double> d = Derive(p);
    EXPECT_GT(d.L[0], d.L[1]);
    EXPECT_GT(d.L[1], d.L[2]);
    EXPECT_GT(d.L[2], d.L[3]);
    EXPECT_EQ(p.g, 9.81);  // none of them sets g
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(LoadParametersFile, SelectedValues) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  EXPECT_EQ(p.track.rho, 7850.0);
  EXPECT_EQ(p.track.s, 9.4e7);
  EXPECT_EQ(p.track.k, 53000.0);
  EXPECT_EQ(p.vehicle.l[4], 9.5);
  EXPECT_EQ(p.vehicle.m[1], 1813.0);
  EXPECT_EQ(p.vehicle.M[2], 32000.0);
  EXPECT_EQ(p.vehicle.Theta[2], 1.97e6);
  EXPECT_EQ(p.vehicle.s[5], 8.6e5);
  EXPECT_EQ(p.vehicle.k[4], 40000.0);
  EXPECT_EQ(p.contact.sH, 2.22e9);
  EXPECT_EQ(p.v, 50.0);

  const Parameters<double> ave =
      LoadParametersFile(kParamsDir + "/ave_s103_ballasted.json");
  EXPECT_EQ(ave.vehicle.l[4], 8.6875);
  EXPECT_EQ(ave.vehicle.M[2], 47800.0);
  EXPECT_EQ(ave.v, 80.0);
  const Parameters<double> slab =
      LoadParametersFile(kParamsDir + "/manchester_slab.json");
  EXPECT_EQ(slab.track.s, 5e8);
}

TEST(ParametersFromJson, OptionalGravity) {
  json j = Manchester();
  j["g"] = 9.80665;
  EXPECT_EQ(ParametersFromJson(j, "p.json").g, 9.80665);
}

void ExpectSameParameters(const Parameters<double>& a, Parameters<double> b) {
  ForEachParameter(a, [&](int i, const double& x) {
    const double y = ParameterByIndex(b, i);
    EXPECT_EQ(std::signbit(x), std::signbit(y)) << ParameterTable()[i].name;
    EXPECT_EQ(x, y) << ParameterTable()[i].name;
  });
  EXPECT_EQ(a.g, b.g);
}

TEST(ParametersToJson, RoundTripsExactlyThroughText) {
  Parameters<double> p = LoadParametersFile(kManchester);
  // Values without a short decimal form, and a negative lever.
  p.track.s = 1.0 / 3.0 * 1e8;
  p.vehicle.Theta[2] = 0.1 + 0.2;
  p.vehicle.h[0] = -0.7;
  p.vehicle.h[1] = std::nextafter(1.0, 2.0);
  p.vehicle.a[2] = 5e-324;  // smallest subnormal
  p.v = 123.456789012345678;
  p.g = 9.80665;
  const nlohmann::ordered_json out = ParametersToJson(p);
  ExpectSameParameters(p,
                       ParametersFromJson(json::parse(out.dump()), "p.json"));
  ExpectSameParameters(p, ParametersFromJson(json(out), "p.json"));
}

TEST(ParametersToJson, PaperKeyOrder) {
  const nlohmann::ordered_json out = ParametersToJson(Parameters<double>());
  std::vector<std::string> top;
  for (const auto& item : out.items()) top.push_back(item.key());
  EXPECT_EQ(
      top, (std::vector<std::string>{"track", "vehicle", "contact", "v", "g"}));
  std::vector<std::string> keys;
  for (const char* group : {"track", "vehicle", "contact"}) {
    for (const auto& item : out[group].items()) keys.push_back(item.key());
  }
  keys.push_back("v");
  ASSERT_EQ(keys.size(), static_cast<std::size_t>(kNumParameters));
  for (int i = 0; i < kNumParameters; ++i) {
    EXPECT_EQ(keys[i], ParameterTable()[i].name);
  }
}

TEST(ParametersToJson, NonFiniteValueIsAnInternalError) {
  Parameters<double> p;
  p.vehicle.m[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ParametersToJson(p), InternalError);
}

TEST(ParametersFromJson, TopLevelMustBeAnObject) {
  const InputError e =
      CatchInputError([] { ParametersFromJson(json::array({1}), "bad.json"); });
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_EQ(e.where(), "");
  EXPECT_THAT(e.detail(), HasSubstr("at the top level, found an array"));
}

TEST(ParametersFromJson, UnknownKeysAtEachLevel) {
  json j = Manchester();
  j["speed"] = 3;
  InputError e = CatchInputError([&] { ParametersFromJson(j, "bad.json"); });
  EXPECT_EQ(e.where(), "");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("unknown key \"speed\""),
                    HasSubstr("track, vehicle, contact, v, g")));

  for (const auto& [group, typo, suggestion] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"track", "rh0", "rho"},
           {"vehicle", "Thetta3", "Theta3"},
           {"contact", "kh", "kH"}}) {
    json k = Manchester();
    k[group][typo] = k[group][suggestion];
    k[group].erase(suggestion);
    e = CatchInputError([&] { ParametersFromJson(k, "bad.json"); });
    EXPECT_EQ(e.where(), "/" + group);
    EXPECT_EQ(
        e.detail(),
        "unknown key \"" + typo + "\" (did you mean \"" + suggestion + "\"?)");
  }
}

TEST(ParametersFromJson, MissingKeyAndMissingGroup) {
  json j = Manchester();
  j["vehicle"].erase("k6");
  InputError e = CatchInputError([&] { ParametersFromJson(j, "bad.json"); });
  EXPECT_EQ(e.where(), "/vehicle/k6");
  EXPECT_THAT(e.detail(),
              HasSubstr("missing key \"k6\" (secondary damping, bogie "
                        "2, N s/m)"));
  j = Manchester();
  j.erase("contact");
  e = CatchInputError([&] { ParametersFromJson(j, "bad.json"); });
  EXPECT_EQ(e.where(), "/contact");
  EXPECT_THAT(e.detail(), HasSubstr("missing key \"contact\""));
  j = Manchester();
  j.erase("v");
  EXPECT_EQ(CatchInputError([&] { ParametersFromJson(j, "bad.json"); }).where(),
            "/v");
}

TEST(ParametersFromJson, GroupMustBeAnObject) {
  const InputError e = ErrorWith("/vehicle", 5);
  EXPECT_EQ(e.where(), "/vehicle");
  EXPECT_THAT(e.detail(),
              HasSubstr("expected a JSON object with the vehicle "
                        "parameters, found 5"));
}

TEST(ParametersFromJson, WrongTypes) {
  EXPECT_EQ(ErrorWith("/track/E", "2.1e11").detail(),
            "the string \"2.1e11\" is not a valid Young's modulus of the rail: "
            "expected a positive number in Pa");
  EXPECT_EQ(
      ErrorWith("/vehicle/M3", nullptr).detail(),
      "null is not a valid carbody mass: expected a positive number in kg");
  EXPECT_THAT(ErrorWith("/contact/sH", true).detail(),
              HasSubstr("true is not a valid linearised Hertz stiffness"));
  EXPECT_THAT(ErrorWith("/vehicle/l1", json::array({1.28})).detail(),
              HasSubstr("an array [1.28] is not a valid"));
  EXPECT_EQ(ErrorWith("/v", json::object()).where(), "/v");
}

TEST(ParametersFromJson, OverflowInTheFileNamesPointerAndUnit) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string path =
      (dir / ("railid_params_inf_" + std::to_string(::getpid()) + ".json"))
          .string();
  std::string text = Manchester().dump();
  text.replace(text.find("94000000.0"), 10, "1e999");
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  const InputError e = CatchInputError([&] { LoadParametersFile(path); });
  std::filesystem::remove(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.where(), "/track/s");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("1e999 is not a valid foundation stiffness"),
                    HasSubstr("overflows"),
                    HasSubstr("in N/m^2")));
}

// Every sign-constrained parameter class: the pointer, the value and the unit.
TEST(ParametersFromJson, SignConstraints) {
  const struct {
    const char* pointer;
    double value;
    const char* expected;
  } cases[] = {
      {"/vehicle/m2",
       -5,
       "-5.0 is not a valid wheelset 2 mass: expected a "
       "positive number in kg"},
      {"/vehicle/M1",
       0,
       "0.0 is not a valid bogie 1 mass: expected a positive "
       "number in kg"},
      {"/vehicle/Theta2", 0, "expected a positive number in kg m^2"},
      {"/track/E", -2.1e11, "expected a positive number in Pa"},
      {"/track/I", -6.11e-5, "expected a positive number in m^4"},
      {"/track/A", -0.015, "expected a positive number in m^2"},
      {"/track/rho", -7850, "expected a positive number in kg/m^3"},
      {"/track/s", 0, "expected a positive number in N/m^2"},
      {"/track/k",
       -1,
       "-1.0 is not a valid foundation damping (both rails): "
       "expected a non-negative number in N s/m^2"},
      {"/vehicle/k3", -8000, "expected a non-negative number in N s/m"},
      {"/vehicle/s5", 0, "expected a positive number in N/m"},
      {"/vehicle/a1", -0.1, "expected a non-negative number in N s^2/m^2"},
      {"/contact/sH", 0, "expected a positive number in N/m"},
      {"/contact/kH", -1, "expected a non-negative number in N s/m"},
      {"/v",
       -50,
       "-50.0 is not a valid vehicle speed: expected a non-negative "
       "number in m/s"},
      {"/vehicle/l1", -1.28, "expected a positive number in m"},
      {"/g",
       0,
       "0.0 is not a valid gravitational acceleration: expected a "
       "positive number in m/s^2"},
      {"/g", -9.81, "expected a positive number in m/s^2"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.pointer);
    const InputError e = ErrorWith(c.pointer, c.value);
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.where(), c.pointer);
    EXPECT_THAT(e.detail(), HasSubstr(c.expected));
  }
  // Zero is allowed where the constraint is non-negative, any sign for h.
  json j = Manchester();
  j["track"]["k"] = 0;
  j["vehicle"]["k1"] = 0;
  j["vehicle"]["h1"] = -0.5;
  j["v"] = 0;
  const Parameters<double> p = ParametersFromJson(j, "ok.json");
  EXPECT_EQ(p.vehicle.h[0], -0.5);
}

TEST(ParametersFromJson, OverlappingBogies) {
  json j = Manchester();
  j["vehicle"]["l5"] = 1.0;
  j["vehicle"]["l6"] = 1.2;  // 2.2 m < (4 x 1.28) / 2 = 2.56 m
  const InputError e =
      CatchInputError([&] { ParametersFromJson(j, "bad.json"); });
  EXPECT_EQ(e.where(), "/vehicle/l5");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("bogies overlap"),
                    HasSubstr("/vehicle/l5 + /vehicle/l6 = 2.2 m"),
                    HasSubstr("2.56 m"),
                    HasSubstr("L2 = -0.28 m"),
                    HasSubstr("L3 = 0.08 m")));
  // Coincident wheelsets 2 and 3 (L2 = L3) are rejected too.
  j["vehicle"]["l5"] = 1.28;
  j["vehicle"]["l6"] = 1.28;
  EXPECT_EQ(CatchInputError([&] { ParametersFromJson(j, "bad.json"); }).where(),
            "/vehicle/l5");
}

TEST(ParametersFromJson, ProductsMustBeRepresentable) {
  const struct {
    std::vector<std::pair<std::string, double>> set;
    const char* where;
    const char* expected;
  } cases[] = {
      {{{"/track/E", 1e300}, {"/track/I", 1e300}},
       "/track/E",
       "bending stiffness E I of inf N m^2"},
      {{{"/track/E", 1e-300}, {"/track/I", 1e-300}},
       "/track/E",
       "bending stiffness E I of 0 N m^2"},
      {{{"/track/rho", 1e-200}, {"/track/A", 1e-200}},
       "/track/rho",
       "mass per length rho A of 0 kg/m"},
      {{{"/vehicle/M3", 1.7e308}, {"/vehicle/M2", 1.7e308}},
       "/vehicle/M3",
       "total weight"},
      {{{"/v", 1e300}}, "/v", "rho A v^2 of inf N"},
      {{{"/contact/sH", 1e-308}}, "/contact/sH", "static contact compression"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.where);
    json j = Manchester();
    for (const auto& [pointer, value] : c.set)
      j[json::json_pointer(pointer)] = value;
    const InputError e =
        CatchInputError([&] { ParametersFromJson(j, "bad.json"); });
    EXPECT_EQ(e.where(), c.where);
    EXPECT_THAT(e.detail(),
                AllOf(HasSubstr(c.expected),
                      HasSubstr("beyond the range of double precision")));
  }
}

TEST(ParameterSpecAt, KnowsEveryParameterAndGravity) {
  ASSERT_TRUE(ParameterSpecAt("/vehicle/m2").has_value());
  EXPECT_EQ(ParameterSpecAt("/vehicle/m2")->unit, "kg");
  EXPECT_EQ(ParameterSpecAt("/v")->sign, NumberSign::kNonNegative);
  EXPECT_EQ(ParameterSpecAt("/g")->unit, "m/s^2");
  EXPECT_FALSE(ParameterSpecAt("/vehicle").has_value());
  EXPECT_FALSE(ParameterSpecAt("/track/m2").has_value());
}

TEST(ApplyParameterOverrides, SetsValuesAndValidatesThem) {
  const Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  const Parameters<double> q =
      ApplyParameterOverrides(p, {"kH=5e4", "s=1.2e8", "v=60"}, "--set");
  EXPECT_EQ(q.contact.kH, 5e4);
  EXPECT_EQ(q.track.s, 1.2e8);
  EXPECT_EQ(q.v, 60.0);
  EXPECT_EQ(q.vehicle.m, p.vehicle.m);
  const InputError typo = CatchInputError(
      [&] { ApplyParameterOverrides(p, {"sh=3e9"}, "--set"); });
  EXPECT_EQ(typo.where(), "--set");
  EXPECT_THAT(typo.detail(), HasSubstr("did you mean sH?"));
  const InputError negative = CatchInputError(
      [&] { ApplyParameterOverrides(p, {"kH=-1"}, "--set"); });
  EXPECT_THAT(negative.detail(),
              AllOf(HasSubstr("/contact/kH"), HasSubstr("N s/m")));
  const InputError not_a_number = CatchInputError(
      [&] { ApplyParameterOverrides(p, {"k=abc"}, "--set"); });
  EXPECT_THAT(not_a_number.detail(), HasSubstr("N s/m^2"));
}

}  // namespace params_json_test
}  // namespace railid
