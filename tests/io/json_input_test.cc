// SPDX-License-Identifier: MIT
// Strict JSON reading: locations (line/column, JSON pointer) and wording of
// every rejection, and that the SAX-built document equals nlohmann's own.

// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build many json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include "railid/io/json_input.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "railid/core/error.h"
#include "testing/test_util.h"

namespace railid {
namespace json_input_test {

using nlohmann::json;
using ::railid::testing::CatchInputError;
using ::railid::testing::TempDir;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const NumberSpec kMass{"wheelset mass", "kg", NumberSign::kPositive};
const NumberSpec kDamping{"damping", "N s/m", NumberSign::kNonNegative};
const NumberSpec kLever{"lever", "m", NumberSign::kAny};

TEST(LineColumn, CountsLinesAndUtf8Characters) {
  EXPECT_EQ(LineColumn("abc", 0), "line 1, column 1");
  EXPECT_EQ(LineColumn("abc", 2), "line 1, column 3");
  EXPECT_EQ(LineColumn("a\nbc", 3), "line 2, column 2");
  // "é" is two bytes but one column.
  EXPECT_EQ(LineColumn("\"\xC3\xA9\" x", 4), "line 1, column 4");
  // Past the end: just after the last character.
  EXPECT_EQ(LineColumn("ab\n", 99), "line 2, column 1");
}

TEST(ParseJsonText, SyntaxErrorHasLineColumnAndEnclosingPointer) {
  const std::string text =
      "{\n  \"track\": {\n    \"rho\": 7850 \"A\": 1\n  }\n}";
  const InputError e = CatchInputError([&] { ParseJsonText(text, "p.json"); });
  EXPECT_EQ(e.file(), "p.json");
  // The offending token "A" ends in column 19 of line 3.
  EXPECT_EQ(e.where(), "line 3, column 19");
  EXPECT_THAT(e.detail(), HasSubstr("syntax error"));
  EXPECT_THAT(e.detail(), HasSubstr("(inside /track)"));
  EXPECT_THAT(e.detail(), Not(HasSubstr("json.exception")));
  EXPECT_THAT(std::string(e.what()),
              HasSubstr("p.json: line 3, column 19: syntax error"));
}

TEST(ParseJsonText, TruncatedDocumentIsUnexpectedEnd) {
  const InputError e =
      CatchInputError([] { ParseJsonText("{\"a\": [1,\n 2", "p.json"); });
  EXPECT_EQ(e.where(), "line 2, column 3");
  EXPECT_THAT(e.detail(), HasSubstr("unexpected end of input"));
  EXPECT_THAT(e.detail(), HasSubstr("(inside /a)"));
}

TEST(ParseJsonText, TrailingGarbageAndTrailingCommaAreErrors) {
  EXPECT_EQ(CatchInputError([] { ParseJsonText("{}\n}", "p.json"); }).where(),
            "line 2, column 1");
  EXPECT_THAT(
      CatchInputError([] { ParseJsonText("{\"a\": 1,}", "p.json"); }).detail(),
      HasSubstr("syntax error"));
}

TEST(ParseJsonText, EmptyOrBlankDocumentSaysEmpty) {
  for (const std::string text : {"", "  \n\t "}) {
    const InputError e =
        CatchInputError([&] { ParseJsonText(text, "p.json"); });
    EXPECT_EQ(e.file(), "p.json");
    EXPECT_EQ(e.where(), "");
    EXPECT_THAT(e.detail(), HasSubstr("empty"));
  }
}

TEST(ParseJsonText, DuplicateKeyNamesItsPointer) {
  const InputError e = CatchInputError([] {
    ParseJsonText("{\"a\": [{\"x\": 1}, {\"y\": {\"z\": 1, \"z\": 2}}]}",
                  "p.json");
  });
  EXPECT_EQ(e.where(), "/a/1/y/z");
  EXPECT_THAT(e.detail(), HasSubstr("duplicate key \"z\""));
}

TEST(ParseJsonText, PointerEscapesSlashAndTilde) {
  const InputError e = CatchInputError(
      [] { ParseJsonText("{\"a/b~c\": 1, \"a/b~c\": 2}", "p.json"); });
  EXPECT_EQ(e.where(), "/a~1b~0c");
  EXPECT_EQ(AppendPointer("/x", "a/b~c"), "/x/a~1b~0c");
}

TEST(ParseJsonText, OverflowNamesPointerValueAndUnit) {
  const NumberSpecAt spec_at = [](const std::string& pointer) {
    return pointer == "/m/1" ? std::optional<NumberSpec>(kMass) : std::nullopt;
  };
  const InputError e = CatchInputError(
      [&] { ParseJsonText("{\"m\": [1, -1e999]}", "p.json", spec_at); });
  EXPECT_EQ(e.where(), "/m/1");
  EXPECT_THAT(e.detail(),
              AllOf(HasSubstr("-1e999 is not a valid wheelset mass"),
                    HasSubstr("overflows"),
                    HasSubstr("expected a positive number in kg")));
  // Without a spec the value and the pointer are still named.
  const InputError bare =
      CatchInputError([] { ParseJsonText("{\"q\": 1e999}", "p.json"); });
  EXPECT_EQ(bare.where(), "/q");
  EXPECT_THAT(bare.detail(), HasSubstr("1e999 overflows a double"));
}

TEST(ParseJsonText, BuildsTheSameDocumentAsNlohmann) {
  const std::string text =
      "\xEF\xBB\xBF{\"a\": [1, -2, 3.5, [], [[true, null]], {\"b\": {}}],"
      " \"s\": \"t\\u00e9\\n\", \"u\": 18446744073709551615, \"e\": 1e-999,"
      " \"o\": {\"p\": [{\"q\": [0]}]}}";
  EXPECT_EQ(ParseJsonText(text, "p.json"), json::parse(text));
  EXPECT_EQ(ParseJsonText("42", "p.json"), json(42));
}

TEST(ParseJsonFile, ReadsAFile) {
  const TempDir dir("railid_json");
  EXPECT_EQ(ParseJsonFile(dir.File("a.json", "{\"x\": [1]}")),
            json::parse("{\"x\": [1]}"));
}

TEST(ParseJsonFile, UnreadableFilesNameThePathAndTheReason) {
  const TempDir dir("railid_json");
  const std::string missing = dir.Path("missing.json");
  const InputError e = CatchInputError([&] { ParseJsonFile(missing); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_THAT(
      e.detail(),
      AllOf(HasSubstr("cannot open"), HasSubstr("No such file or directory")));
  const InputError folder = CatchInputError([&] { ParseJsonFile(dir.path()); });
  EXPECT_EQ(folder.file(), dir.path());
  EXPECT_THAT(folder.detail(), HasSubstr("Is a directory"));
}

TEST(ParseJsonFile, SyntaxErrorNamesTheFile) {
  const TempDir dir("railid_json");
  const std::string path = dir.File("bad.json", "{\n\n  \"x\": tru }");
  const InputError e = CatchInputError([&] { ParseJsonFile(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.where(), HasSubstr("line 3, column"));
}

TEST(ClosestName, SuggestsOnlyAUniquePlausibleTypo) {
  const std::vector<std::string> vehicle = {
      "Theta1", "Theta2", "Theta3", "m1", "m2", "M1", "s5", "k5"};
  EXPECT_EQ(ClosestName("Thetta3", vehicle), "Theta3");
  EXPECT_EQ(ClosestName("theta3", vehicle), "Theta3");
  EXPECT_EQ(ClosestName("Thtea2", vehicle), "Theta2");  // transposition
  EXPECT_EQ(ClosestName("kH", {"sH", "kH"}), "kH");
  EXPECT_EQ(ClosestName("kh", {"sH", "kH"}), "kH");
  EXPECT_EQ(ClosestName("m5", vehicle), "");  // ties m1, m2, M1, s5, k5
  EXPECT_EQ(ClosestName("speed", {"track", "vehicle", "contact", "v", "g"}),
            "");
  EXPECT_EQ(ClosestName("x", {}), "");
}

TEST(ReadObjectKeys, RejectsNonObjects) {
  const JsonPath at{"p.json", "/vehicle"};
  const InputError e = CatchInputError(
      [&] { ReadObjectKeys(json("abc"), at, "the vehicle parameters", {}); });
  EXPECT_EQ(e.where(), "/vehicle");
  EXPECT_THAT(e.detail(),
              HasSubstr("expected a JSON object with the vehicle "
                        "parameters, found the string \"abc\""));
  const InputError root = CatchInputError([] {
    ReadObjectKeys(json::array(), JsonPath{"p.json", ""}, "the set", {});
  });
  EXPECT_THAT(root.detail(),
              HasSubstr("at the top level, found an empty array"));
}

TEST(ReadObjectKeys, UnknownKeyWithSuggestion) {
  const json j = {{"Theta1", 1}, {"Thetta3", 2}};
  const InputError e = CatchInputError([&] {
    ReadObjectKeys(j,
                   JsonPath{"x.json", "/vehicle"},
                   "the vehicle parameters",
                   {{"Theta1"}, {"Theta2"}, {"Theta3"}});
  });
  EXPECT_EQ(
      std::string(e.what()),
      "x.json: /vehicle: unknown key \"Thetta3\" (did you mean \"Theta3\"?)");
}

TEST(ReadObjectKeys, UnknownKeyWithoutSuggestionListsAllowedKeys) {
  const json j = {{"a", 1}, {"zzz", 2}};
  const InputError e = CatchInputError([&] {
    ReadObjectKeys(
        j, JsonPath{"x.json", "/g"}, "the group", {{"a"}, {"b", false}});
  });
  EXPECT_EQ(e.where(), "/g");
  EXPECT_THAT(e.detail(),
              HasSubstr("unknown key \"zzz\" in the group; the "
                        "allowed keys are a, b"));
}

TEST(ReadObjectKeys, MissingKeysNameTheFirstWithHintAndListTheRest) {
  const json j = {{"a", 1}};
  const InputError e = CatchInputError([&] {
    ReadObjectKeys(j,
                   JsonPath{"x.json", "/g"},
                   "the group",
                   {{"a"}, {"b", true, "bee, kg"}, {"c"}, {"d", false}, {"e"}});
  });
  EXPECT_EQ(e.where(), "/g/b");
  EXPECT_THAT(e.detail(),
              HasSubstr("missing key \"b\" (bee, kg) in the group; "
                        "also missing: c, e"));
  // Optional keys may be absent.
  ReadObjectKeys(
      j, JsonPath{"x.json", "/g"}, "the group", {{"a"}, {"d", false}});
}

TEST(ReadNumber, AcceptsFiniteNumbersOfEveryJsonKind) {
  const JsonPath at{"p.json", "/x"};
  EXPECT_EQ(ReadNumber(json(3), at, kMass), 3.0);
  EXPECT_EQ(ReadNumber(json(3u), at, kMass), 3.0);
  EXPECT_EQ(ReadNumber(json(0.25), at, kMass), 0.25);
  EXPECT_EQ(ReadNumber(json(-7.5), at, kLever), -7.5);
  EXPECT_EQ(ReadNumber(json(0), at, kDamping), 0.0);
  EXPECT_EQ(ReadNumber(json(-0.0), at, kDamping), 0.0);
}

TEST(ReadNumber, RejectsNonNumbersNamingValueAndUnit) {
  const JsonPath at{"p.json", "/vehicle/m2"};
  const struct {
    json value;
    const char* shown;
  } cases[] = {
      {json(nullptr), "null"},
      {json("1813"), "the string \"1813\""},
      {json(true), "true"},
      {json::array({1813}), "an array [1813]"},
      {json::object({{"value", 1813}}), "an object {\"value\":1813}"},
  };
  for (const auto& c : cases) {
    const InputError e =
        CatchInputError([&] { ReadNumber(c.value, at, kMass); });
    EXPECT_EQ(e.where(), "/vehicle/m2");
    EXPECT_EQ(e.detail(),
              std::string(c.shown) +
                  " is not a valid wheelset mass: expected a "
                  "positive number in kg");
  }
}

TEST(ReadNumber, RejectsNonFiniteNumbers) {
  const JsonPath at{"p.json", "/x"};
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(
      CatchInputError([&] { ReadNumber(json(inf), at, kLever); }).detail(),
      AllOf(HasSubstr("inf is not a valid lever"),
            HasSubstr("not finite"),
            HasSubstr("in m")));
  EXPECT_THAT(
      CatchInputError([&] { ReadNumber(json(nan), at, kLever); }).detail(),
      HasSubstr("nan is not a valid lever"));
}

TEST(ReadNumber, EnforcesSign) {
  const JsonPath at{"p.json", "/x"};
  EXPECT_EQ(
      CatchInputError([&] { ReadNumber(json(-5), at, kMass); }).detail(),
      "-5 is not a valid wheelset mass: expected a positive number in kg");
  EXPECT_EQ(
      CatchInputError([&] { ReadNumber(json(0.0), at, kMass); }).detail(),
      "0.0 is not a valid wheelset mass: expected a positive number in kg");
  EXPECT_EQ(
      CatchInputError([&] { ReadNumber(json(-1e-9), at, kDamping); }).detail(),
      "-1e-09 is not a valid damping: expected a non-negative number in "
      "N s/m");
  EXPECT_EQ(ExpectedNumber(NumberSpec{"ratio", "", NumberSign::kAny}),
            "a finite number (dimensionless)");
}

TEST(ReadNumberMember, MissingKeyNamesThePointer) {
  const InputError e = CatchInputError([] {
    ReadNumberMember(
        json::object(), "m1", JsonPath{"p.json", "/vehicle"}, kMass);
  });
  EXPECT_EQ(e.where(), "/vehicle/m1");
  EXPECT_THAT(e.detail(), HasSubstr("missing key \"m1\""));
}

TEST(ReadOptionalNumberMember, DefaultWhenAbsentValidatedWhenPresent) {
  const JsonPath root{"p.json", ""};
  EXPECT_EQ(ReadOptionalNumberMember(json::object(), "g", root, kMass, 9.81),
            9.81);
  EXPECT_EQ(ReadOptionalNumberMember(json{{"g", 9.5}}, "g", root, kMass, 9.81),
            9.5);
  const InputError e = CatchInputError([&] {
    ReadOptionalNumberMember(json{{"g", nullptr}}, "g", root, kMass, 9.81);
  });
  EXPECT_EQ(e.where(), "/g");
}

TEST(DescribeJsonValue, ShortensLongValues) {
  const std::string shown = DescribeJsonValue(json(std::string(200, 'x')));
  EXPECT_LT(shown.size(), 80u);
  EXPECT_THAT(shown, HasSubstr("..."));
}

}  // namespace json_input_test
}  // namespace railid
