// SPDX-License-Identifier: MIT
// CSV as measurement systems export it: separators, decimal commas, column
// mappings, declared units (and headers that contradict them), rounded time
// and position stamps, missing samples. The expected values are written
// into the texts by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "railid/io/csv_import.h"
#include "railid/io/csv_rows.h"
#include "testing/test_util.h"

namespace railid {
namespace csv_dialect_test {

using ::railid::testing::CatchInputError;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr char kFile[] = "f.csv";

TEST(CsvDelimiter, DetectedFromTheContentLines) {
  EXPECT_EQ(DetectCsvDelimiter("# c;o;m\nt,F1\n0,1\n"), ',');
  EXPECT_EQ(DetectCsvDelimiter("t;F1\n0,5;1,25\n1,0;2\n"), ';');
  EXPECT_EQ(DetectCsvDelimiter("Time [s]\tF 1\n0\t1\n"), '\t');
  EXPECT_EQ(DetectCsvDelimiter("a|b\n1|2\n"), '|');
  EXPECT_EQ(DetectCsvDelimiter("  1.5   2\n3  4e3\n"), kBlankSeparator);
  // Inconsistent rows: the comma, so that the column count is reported.
  EXPECT_EQ(DetectCsvDelimiter("1,2,3\n1,2\n"), ',');
  const std::vector<CsvRow> rows = SplitCsvRows(" 1.5\t 2 \n", kBlankSeparator);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_THAT(rows[0].fields, ElementsAre("1.5", "2"));
}

TEST(CsvDialect, SemicolonDecimalCommaKiloNewtonAndMilliseconds) {
  CsvImportOptions o;
  o.force_unit = {"kN", 1e3};
  o.time_unit = {"ms", 1e-3};
  const ForceCsv f = ParseForceCsv(
      "Zeit [ms];F1 [kN];F2 [kN];F3 [kN];F4 [kN]\r\n"
      "0,0;100,5;101;102,25;103\r\n"
      "250,0;99,5;100;101;102,125\r\n",
      kFile,
      4.0,
      0.0,
      "--rate",
      o);
  EXPECT_EQ(f.delimiter, ';');
  EXPECT_TRUE(f.decimal_comma);
  EXPECT_TRUE(f.has_time);
  EXPECT_THAT(f.record.contact_force[0], ElementsAre(100500.0, 99500.0));
  EXPECT_THAT(f.record.contact_force[2], ElementsAre(102250.0, 101000.0));
  EXPECT_THAT(f.record.contact_force[3], ElementsAre(103000.0, 102125.0));
  // A decimal comma needs another separator.
  CsvImportOptions comma;
  comma.dialect.delimiter = ',';
  comma.dialect.decimal = DecimalMark::kComma;
  EXPECT_EQ(CatchInputError([&] {
              ParseForceCsv("1,2,3,4\n1,2,3,4\n", kFile, 1.0, 0.0, "r", comma);
            }).where(),
            "delimiter");
}

TEST(CsvDialect, ColumnsByHeaderNameOrNumberOthersIgnored) {
  CsvImportOptions o;
  o.dialect.columns = {{"t", "Time"},
                       {"F1", "Axle1"},
                       {"F2", "Axle2"},
                       {"F3", "6"},
                       {"F4", "axle4"},
                       {"x", "Pos"}};
  const ForceCsv f = ParseForceCsv(
      "Time (s)\tSpeed\tAxle4 [N]\tAxle2\tAxle1\tAxle3\n"
      "0\t50\t4\t2\t1\t3\n"
      "0.5\t50\t8\t6\t5\t7\n",
      kFile,
      2.0,
      0.0,
      "--rate",
      o);
  EXPECT_TRUE(f.has_time);
  EXPECT_EQ(f.ignored_columns, 1u);
  EXPECT_THAT(f.record.contact_force[0], ElementsAre(1, 5));
  EXPECT_THAT(f.record.contact_force[1], ElementsAre(2, 6));
  EXPECT_THAT(f.record.contact_force[2], ElementsAre(3, 7));
  EXPECT_THAT(f.record.contact_force[3], ElementsAre(4, 8));
  o.dialect.columns[1] = {"F1", "Axel1"};
  const InputError e = CatchInputError([&] {
    ParseForceCsv(
        "Time;Axle1;Axle2;Axle3;Axle4;v\n0;1;2;3;4;5\n0,5;1;2;3;4;5\n",
        kFile,
        2.0,
        0.0,
        "--rate",
        o);
  });
  EXPECT_EQ(e.where(), "columns");
  EXPECT_THAT(e.detail(), HasSubstr("F1=Axel1: no column \"Axel1\""));
  EXPECT_THAT(e.detail(), HasSubstr("did you mean \"Axle1\""));
  // Six columns and no mapping: the layout error, as before.
  EXPECT_THAT(CatchInputError([] {
                ParseForceCsv("1,2,3,4,5,6\n1,2,3,4,5,6\n", kFile, 1.0, 0.0);
              }).detail(),
              HasSubstr("found 6 columns"));
}

TEST(CsvDialect, HeaderUnitMustAgreeWithTheDeclaredOne) {
  const InputError e = CatchInputError([] {
    ParseForceCsv("F1 [kN],F2,F3,F4\n1,2,3,4\n1,2,3,4\n", kFile, 1.0, 0.0);
  });
  EXPECT_EQ(e.where(), "force_unit");
  EXPECT_THAT(e.detail(),
              HasSubstr("f.csv: line 1, column 1: the header "
                        "\"F1 [kN]\" states kN but the column is "
                        "read in N"));
  CsvImportOptions o;
  o.position_unit = {"mm", 1e-3};
  EXPECT_EQ(CatchInputError([&] {
              ParseProfileGridCsvWith("x_mm,r [mm]\n0,0\n1,0\n", "r.csv", o);
            }).where(),
            "irregularity_unit");
}

TEST(CsvStamps, TimeRoundedToATenthOfAMillisecondPasses) {
  // 2048 Hz: a period of 0.48828125 ms, printed to 0.1 ms (rounding up to
  // 0.05 ms, 10 % of a period: beyond 1 % of a period, within the precision).
  CsvImportOptions o;
  o.time_unit = {"ms", 1e-3};
  std::string text = "t,F1,F2,F3,F4\n";
  for (int n = 0; n < 400; ++n) {
    char line[80];
    std::snprintf(line, sizeof line, "%.1f,1,2,3,4\n", 1e3 * n / 2048.0);
    text += line;
  }
  const ForceCsv f = ParseForceCsv(text, kFile, 2048.0, 0.0, "--rate", o);
  EXPECT_GT(f.max_time_deviation, 0.01 / 2048.0);
  EXPECT_LE(f.max_time_deviation, 0.05e-3 + 1e-12);
  EXPECT_DOUBLE_EQ(f.time_half_quantum, 0.05e-3);
  // The same stamps do not fit 2000 Hz.
  EXPECT_THAT(CatchInputError([&] {
                ParseForceCsv(text, kFile, 2000.0, 0.0, "--rate", o);
              }).detail(),
              HasSubstr("beyond the stamps' printed precision"));
}

TEST(CsvStamps, PositionsToSevenDecimalsPassAndGiveTheGrid) {
  // dx = 0.0146484375 m printed to 7 decimals: "0.0292969" is 0.0146485 m
  // after "0.0146484" (the example), within the printed precision.
  std::string text = "x [m],r [m]\n";
  for (int j = 0; j < 5000; ++j) {
    char line[80];
    std::snprintf(line,
                  sizeof line,
                  "%.7f,%.6e\n",
                  1000.0 + j * 0.0146484375,
                  1e-3 * std::sin(0.01 * j));
    text += line;
  }
  const ProfileGridCsv g = ParseProfileGridCsvWith(text, "r.csv", {});
  EXPECT_TRUE(g.rounding_allowed);
  EXPECT_DOUBLE_EQ(g.position_half_quantum, 5e-8);
  EXPECT_EQ(g.profile.x_start, 1000.0);
  EXPECT_NEAR(g.profile.dx, 0.0146484375, 1e-7 / 5000.0);
  // A missing row is still a non-uniform grid.
  const std::size_t cut = text.find("1000.0439453");
  ASSERT_NE(cut, std::string::npos);
  std::string gap = text;
  gap.erase(cut, gap.find('\n', cut) + 1 - cut);
  const InputError e =
      CatchInputError([&] { ParseProfileGridCsvWith(gap, "r.csv", {}); });
  EXPECT_EQ(e.where(), "line 5, column 1");
  EXPECT_THAT(e.detail(), HasSubstr("uniform grid"));
}

TEST(CsvMissing, EmptyAndNaNForcesAreMissingSamplesWhenAllowed) {
  const std::string text = "F1;F2;F3;F4\n1;;3;4\n5;6;NaN;8\n9;10;11;nan\n";
  CsvImportOptions o;
  o.allow_missing_forces = true;
  const ForceCsv f = ParseForceCsv(text, kFile, 1.0, 0.0, "--rate", o);
  EXPECT_EQ(f.missing_samples, 3u);
  EXPECT_EQ(f.first_missing_line, 2u);
  EXPECT_TRUE(std::isnan(f.record.contact_force[1][0]));
  EXPECT_TRUE(std::isnan(f.record.contact_force[2][1]));
  EXPECT_TRUE(std::isnan(f.record.contact_force[3][2]));
  EXPECT_EQ(f.record.contact_force[0][2], 9.0);
  const InputError e = CatchInputError(
      [&] { ParseForceCsv(text, kFile, 1.0, 0.0, "--rate", {}); });
  EXPECT_EQ(e.where(), "line 2, column 2");
  EXPECT_THAT(e.detail(), HasSubstr("an empty field"));
}

TEST(CsvMissing, AProfileGapNamesItsLine) {
  const InputError e = CatchInputError(
      [] { ParseProfileGridCsvWith("x;r\n0;0\n0,5;NaN\n1;0\n", "r.csv", {}); });
  EXPECT_EQ(e.file(), "r.csv");
  EXPECT_EQ(e.where(), "line 3, column 2");
  EXPECT_THAT(e.detail(), HasSubstr("cannot have gaps"));
}

}  // namespace csv_dialect_test
}  // namespace railid
