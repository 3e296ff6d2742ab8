// SPDX-License-Identifier: MIT
// Force records and irregularity grids from CSV: the accepted layouts (with
// and without a time column or header, comments, blank lines, CRLF, a
// byte-order mark) and every rejection, with its file, line and column.
#include "railid/io/csv_import.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "testing/test_util.h"

namespace railid {
namespace csv_import_test {

using ::railid::testing::CatchInputError;
using ::railid::testing::TempDir;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr char kFile[] = "forces.csv";

// The rate named in messages as the command line names it.
ForceCsv Parse(const std::string& text, double rate = 4.0, double x0 = 0.0) {
  return ParseForceCsv(text, kFile, rate, x0, "--rate");
}

void ExpectError(const std::string& text,
                 const std::string& where,
                 const std::vector<std::string>& parts,
                 double rate = 4.0) {
  SCOPED_TRACE(text);
  const InputError e = CatchInputError([&] { Parse(text, rate); });
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.where(), where);
  for (const std::string& part : parts)
    EXPECT_THAT(e.detail(), HasSubstr(part));
}

// ---------------------------------------------------------------------------
// Forces, good files.

TEST(ForceCsv, FourColumnsWithHeaderCommentsAndBlankLines) {
  const ForceCsv f = Parse(
      "# measured on the test line\n"
      "F1,F2,F3,F4\n"
      "\n"
      "89140, 90080 ,90309,89653\n"
      "# a comment line\n"
      "89961,90336,89805,88771   # trailing comment\n"
      "  \t\n"
      "9.0338e4,+89943,-1.5,0\n",
      4.0,
      -12.5);
  EXPECT_FALSE(f.has_time);
  EXPECT_EQ(f.data_rows, 3u);
  EXPECT_EQ(f.record.sample_rate, 4.0);
  EXPECT_EQ(f.record.x0, -12.5);
  EXPECT_THAT(f.record.contact_force[0], ElementsAre(89140, 89961, 90338));
  EXPECT_THAT(f.record.contact_force[1], ElementsAre(90080, 90336, 89943));
  EXPECT_THAT(f.record.contact_force[2], ElementsAre(90309, 89805, -1.5));
  EXPECT_THAT(f.record.contact_force[3], ElementsAre(89653, 88771, 0));
}

TEST(ForceCsv, FourColumnsWithoutHeader) {
  const ForceCsv f = Parse("1,2,3,4\n5,6,7,8");  // no final newline
  EXPECT_FALSE(f.has_time);
  EXPECT_THAT(f.record.contact_force[0], ElementsAre(1, 5));
  EXPECT_THAT(f.record.contact_force[3], ElementsAre(4, 8));
}

TEST(ForceCsv, TimeColumnByHeaderName) {
  for (const std::string name :
       {"t", "time", "T", "Time [s]", "t (s)", "time_s", "\"t\""}) {
    SCOPED_TRACE(name);
    const ForceCsv f = Parse(name +
                             ",F1 [N],F2 [N],F3 [N],F4 [N]\n"
                             "10.0,1,2,3,4\n"
                             "10.25,5,6,7,8\n"
                             "10.5,9,10,11,12\n");
    EXPECT_TRUE(f.has_time);
    EXPECT_EQ(f.t_first, 10.0);
    EXPECT_EQ(f.data_rows, 3u);
    EXPECT_THAT(f.record.contact_force[0], ElementsAre(1, 5, 9));
    EXPECT_THAT(f.record.contact_force[3], ElementsAre(4, 8, 12));
  }
}

TEST(ForceCsv, TimeColumnByCountWithoutHeader) {
  // Times printed to 4 decimals at 3 Hz: within 1 % of a sample period.
  const ForceCsv f =
      Parse("0,1,2,3,4\n0.3333,5,6,7,8\n0.6667,9,10,11,12\n", 3.0);
  EXPECT_TRUE(f.has_time);
  EXPECT_EQ(f.t_first, 0.0);
  EXPECT_THAT(f.record.contact_force[1], ElementsAre(2, 6, 10));
}

TEST(ForceCsv, CrlfAndByteOrderMark) {
  const ForceCsv f = Parse(
      "\xEF\xBB\xBFtime,F1,F2,F3,F4\r\n"
      "# comment\r\n"
      "\r\n"
      "0,1,2,3,4\r\n"
      "0.25,5,6,7,8\r\n");
  EXPECT_TRUE(f.has_time);
  EXPECT_THAT(f.record.contact_force[0], ElementsAre(1, 5));
  EXPECT_THAT(f.record.contact_force[3], ElementsAre(4, 8));
}

TEST(ForceCsv, ShortestRoundTripNumbersComeBackExactly) {
  const double x = 89140.123456789012;
  char text[128];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g,%.17g\n", x, x, x, x);
  const ForceCsv f = Parse(std::string(text) + text);
  EXPECT_EQ(f.record.contact_force[2][1], x);
}

TEST(ForceCsv, LoadsFromFile) {
  const TempDir dir("railid_csv");
  const std::string path =
      dir.File("f.csv", "t,F1,F2,F3,F4\n0,1,2,3,4\n0.5,5,6,7,8\n");
  const ForceCsv f = LoadForceCsv(path, 2.0, 3.0);
  EXPECT_TRUE(f.has_time);
  EXPECT_EQ(f.record.x0, 3.0);
  EXPECT_THAT(f.record.contact_force[3], ElementsAre(4, 8));
}

// ---------------------------------------------------------------------------
// Forces, errors.

TEST(ForceCsvError, NotANumberNamesLineColumnAndValue) {
  ExpectError(
      "F1,F2,F3,F4\n1,2,3,4\n1,abc,3,4\n",
      "line 3, column 2",
      {"the text \"abc\"", "wheel 2 contact force", "finite number in N"});
  // With a time column the forces are columns 2..5.
  ExpectError("t,F1,F2,F3,F4\n0,1,2,3,4\n0.25,1,2,3,x4\n",
              "line 3, column 5",
              {"\"x4\"", "wheel 4 contact force"});
}

TEST(ForceCsvError, EmptyField) {
  ExpectError("1,2,3,4\n1,2,,4\n",
              "line 2, column 3",
              {"an empty field", "wheel 3 contact force"});
}

TEST(ForceCsvError, NonFiniteAndOutOfRange) {
  ExpectError(
      "1,2,3,4\nnan,2,3,4\n", "line 2, column 1", {"\"nan\"", "finite"});
  ExpectError("1,2,3,4\n1,inf,3,4\n", "line 2, column 2", {"\"inf\""});
  ExpectError("1,2,3,4\n1,2,1e999,4\n",
              "line 2, column 3",
              {"\"1e999\"", "out of the range of a double"});
}

TEST(ForceCsvError, RowWithWrongColumnCount) {
  ExpectError("F1,F2,F3,F4\n1,2,3,4\n\n1,2,3\n",
              "line 4",
              {"found 3 columns", "expected 4 as in the header on line 1"});
  ExpectError("1,2,3,4\n1,2,3,4,5\n",
              "line 2",
              {"found 5 columns", "expected 4 as in the first row, line 1"});
  // A trailing comma is one more (empty) column.
  ExpectError("1,2,3,4\n1,2,3,4,\n", "line 2", {"found 5 columns"});
}

TEST(ForceCsvError, TableWithWrongColumnCount) {
  ExpectError(
      "# header next\nF1,F2,F3\n1,2,3\n",
      "line 2",
      {"found 3 columns in the header", "4 comma-separated force columns"});
  ExpectError("1,2,3,4,5,6\n1,2,3,4,5,6\n", "line 1", {"found 6 columns"});
}

TEST(ForceCsvError, TimeHeaderWithOnlyThreeForces) {
  ExpectError("time,F1,F2,F3\n0,1,2,3\n",
              "line 1, column 1",
              {"\"time\"", "only 3 force columns"});
}

TEST(ForceCsvError, TimeColumnInconsistentWithTheRate) {
  ExpectError("t,F1,F2,F3,F4\n0,1,2,3,4\n0.25,1,2,3,4\n0.6,1,2,3,4\n",
              "line 4, column 1",
              {"\"0.6\"", "sample 2", "0.5 s", "--rate 4 Hz"});
  // A wrong --rate is caught on the second row.
  ExpectError("t,F1,F2,F3,F4\n0,1,2,3,4\n0.25,1,2,3,4\n",
              "line 3, column 1",
              {"sample 1", "--rate 2 Hz"},
              2.0);
  ExpectError("t,F1,F2,F3,F4\n0,1,2,3,4\nnow,1,2,3,4\n",
              "line 3, column 1",
              {"\"now\"", "time t", "in s"});
}

TEST(ForceCsvError, TooFewRows) {
  ExpectError("F1,F2,F3,F4\n1,2,3,4\n", "", {"found 1 data row", "at least 2"});
  ExpectError("# nothing\nF1,F2,F3,F4\n\n", "", {"found no data rows"});
  ExpectError("", "", {"found no data rows"});
}

TEST(ForceCsvError, BadRateAndX0NameTheOption) {
  const InputError rate = CatchInputError(
      [] { ParseForceCsv("1,2,3,4\n1,2,3,4\n", kFile, 0.0, 0.0); });
  EXPECT_EQ(rate.where(), "sample_rate");
  EXPECT_THAT(rate.detail(), HasSubstr("positive"));
  const InputError x0 = CatchInputError(
      [] { ParseForceCsv("1,2,3,4\n1,2,3,4\n", kFile, 1.0, std::nan("")); });
  EXPECT_EQ(x0.where(), "x0");
}

TEST(ForceCsvError, WrongTimeNamesTheRateAsTheCallerDoes) {
  const std::string text = "0,1,2,3,4\n0.5,5,6,7,8\n";
  const InputError by_field = CatchInputError(
      [&] { ParseForceCsv(text, kFile, 4.0, 0.0); });
  EXPECT_EQ(by_field.where(), "line 2, column 1");
  EXPECT_THAT(by_field.detail(),
              HasSubstr("expected uniform sampling at sample_rate 4 Hz"));
  const InputError by_flag = CatchInputError(
      [&] { ParseForceCsv(text, kFile, 4.0, 0.0, "--rate"); });
  EXPECT_THAT(by_flag.detail(),
              HasSubstr("expected uniform sampling at --rate 4 Hz, to 1 % of "
                        "a sample period"));
}

TEST(ForceCsvError, MissingFile) {
  const TempDir dir("railid_csv");
  const std::string path = dir.Path("none.csv");
  const InputError e = CatchInputError([&] { LoadForceCsv(path, 1.0, 0.0); });
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.detail(), HasSubstr("cannot open the file"));
}

// ---------------------------------------------------------------------------
// Irregularity grids.

constexpr char kProfileFile[] = "r.csv";

SampledProfile ParseGrid(const std::string& text) {
  return ParseProfileGridCsv(text, kProfileFile);
}

void ExpectGridError(const std::string& text,
                     const std::string& where,
                     const std::vector<std::string>& parts) {
  SCOPED_TRACE(text);
  const InputError e = CatchInputError([&] { ParseGrid(text); });
  EXPECT_EQ(e.file(), kProfileFile);
  EXPECT_EQ(e.where(), where);
  for (const std::string& part : parts)
    EXPECT_THAT(e.detail(), HasSubstr(part));
}

TEST(ProfileGridCsv, UniformGridWithHeaderAndComments) {
  const SampledProfile p = ParseGrid(
      "# measured profile\n"
      "x [m],r [m]\n"
      "-1.0,1e-4\n"
      "-0.5,2e-4  # note\n"
      "\n"
      "0.0,-3e-4\n"
      "0.5,0\n");
  EXPECT_EQ(p.x_start, -1.0);
  EXPECT_EQ(p.dx, 0.5);
  EXPECT_THAT(p.values, ElementsAre(1e-4, 2e-4, -3e-4, 0.0));
}

TEST(ProfileGridCsv, SpacingComesBackAsTheDecimalItWasWrittenFrom) {
  // x_j = x_start + j dx computed in double and printed in shortest form:
  // the steps differ in the last bits, the grid comes back with dx = 0.005.
  for (const double x_start : {-200.0, 0.0, 1.0e6 + 0.125}) {
    SCOPED_TRACE(x_start);
    std::string text = "x,r\r\n";
    for (int j = 0; j < 5000; ++j) {
      char line[80];
      std::snprintf(line,
                    sizeof line,
                    "%.17g,%.17g\r\n",
                    x_start + j * 0.005,
                    1e-3 * std::sin(0.01 * j));
      text += line;
    }
    const SampledProfile p = ParseGrid(text);
    EXPECT_EQ(p.x_start, x_start);
    EXPECT_EQ(p.dx, 0.005);
    ASSERT_EQ(p.values.size(), 5000u);
    EXPECT_EQ(p.values[4999], 1e-3 * std::sin(0.01 * 4999));
  }
}

TEST(ProfileGridCsv, WithoutHeaderAndLoadedFromFile) {
  const TempDir dir("railid_csv");
  const SampledProfile p =
      LoadProfileGridCsv(dir.File("r.csv", "2,0.1\n2.25,0.2\n"));
  EXPECT_EQ(p.x_start, 2.0);
  EXPECT_EQ(p.dx, 0.25);
  EXPECT_THAT(p.values, ElementsAre(0.1, 0.2));
}

TEST(ProfileGridCsvError, NonUniformStepNamesTheLine) {
  ExpectGridError("x,r\n0,0\n1,0\n2,0\n3.001,0\n4,0\n",
                  "line 5, column 1",
                  {"\"3.001\"",
                   "1.001 m after x = \"2\" m on line 4",
                   "lines 2 and 3 is dx = 1 m",
                   "uniform grid"});
  // A missing row.
  ExpectGridError("0,0\n0.5,0\n1.5,0\n", "line 3, column 1", {"dx = 0.5 m"});
  // Just above the tolerance.
  ExpectGridError("0,0\n1,0\n2.000000002,0\n", "line 3, column 1", {"1e-9"});
}

TEST(ProfileGridCsvError, PositionsNotIncreasing) {
  ExpectGridError("x,r\n1,0\n1,0\n",
                  "line 3, column 1",
                  {"\"1\" m is not greater than x = \"1\" m on line 2"});
  ExpectGridError("1,0\n0,0\n", "line 2, column 1", {"not greater"});
}

TEST(ProfileGridCsvError, BadCells) {
  ExpectGridError("x,r\n0,0\n1,bump\n",
                  "line 3, column 2",
                  {"\"bump\"", "irregularity r", "in m"});
  ExpectGridError(
      "x,r\n0,0\n,0\n", "line 3, column 1", {"an empty field", "position x"});
}

TEST(ProfileGridCsvError, WrongColumnsAndRows) {
  ExpectGridError("x,r,extra\n0,0,0\n",
                  "line 1",
                  {"found 3 columns in the header", "x [m], r [m]"});
  ExpectGridError("0,0\n1,0,7\n", "line 2", {"found 3 columns", "expected 2"});
  ExpectGridError("x,r\n0,0\n", "", {"found 1 data row", "at least 2"});
  ExpectGridError("x,r\n", "", {"found no data rows"});
}

}  // namespace csv_import_test
}  // namespace railid
