// SPDX-License-Identifier: MIT
// `identify import` of files as measurement systems export them: the first
// second of a bundled dataset written by tests/cli/export_styles.py in three
// styles (separators ';', tab, blanks; decimal comma; headers with units,
// extra and reordered columns; kN, ms, mm, um; rounded time and position
// stamps; missing samples) comes back as the bundled values to the precision
// the files were printed with. The reference is the bundled dataset itself;
// the files are formatted by the script, not by railid. Unit mistakes exit 2
// naming the unit.
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "railid/io/dataset_json.h"
#include "testing/cli_runner.h"
#include "testing/script_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace import_export_styles_test {

using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kBundled = RAILID_SOURCE_DIR
    "/datasets/synthetic/manchester_ballasted_german_low_50ms_noise0.json";

// The exported part: 1 s of forces (2048 samples at 2048 Hz) and the profile
// points from x = 1010 m on, covering the wheels over that second
// (x0 = 1029.3 m, v = 50 m/s, wheels within 11 m of the carbody centre).
constexpr int kSamples = 2048;
constexpr int kFirstPoint = 82740;  // x = 1010.01 m at dx = 0.01220703125 m
constexpr int kPoints = 7400;       // to 1100.3 m

struct Style {
  std::string name;
  std::string forces, profile;     // file names in the export folder
  std::vector<std::string> flags;  // import flags beyond the files
  double force_tolerance;          // [N] absolute
  double force_relative;           // [-]
  double r_tolerance;              // [m] absolute
  double r_relative;               // [-]
  double x_tolerance;  // [m]: half a unit of the positions' last digit
  std::vector<std::string> stderr_parts;
  bool gaps;  // wheel 2 at n = 100, wheel 3 at n = 200
};

std::vector<Style> Styles() {
  return {
      {"A_semicolon_decimal_comma_kN_ms_mm",
       "A_forces.csv",
       "A_profile.csv",
       {"--columns",
        "t=Zeit,F1=Radsatz1,F2=Radsatz2,F3=Radsatz3,F4=Radsatz4,x=Weg,r=Hoehe",
        "--force-unit",
        "kN",
        "--time-unit",
        "ms",
        "--irregularity-unit",
        "mm"},
       0.05,
       1e-12,  // kN to 4 decimals
       5e-10,
       1e-12,  // mm to 6 decimals
       5e-8,   // m to 7 decimals
       {"separator ';', decimal comma, 1 column ignored",
        "time stamps accepted as uniform",
        "positions accepted as a uniform",
        "2 missing force samples",
        "first on line 102"},
       true},
      {"B_tab_reordered_N_um",
       "B_forces.txt",
       "B_profile.txt",
       {"--columns",
        "t=Time,F1=F1,F2=F2,F3=F3,F4=F4,x=x,r=r",
        "--position-unit",
        "mm",
        "--irregularity-unit",
        "um"},
       0.005,
       1e-12,  // N to 2 decimals
       5e-10,
       1e-12,  // um to 3 decimals
       5e-8,   // mm to 4 decimals
       {"separator tab, 1 column ignored", "x in mm, r in um"},
       false},
      {"C_blanks_no_header_exponents",
       "C_forces.dat",
       "C_profile.dat",
       {},
       1e-9,
       5e-10,  // 10 significant digits
       1e-18,
       5e-10,
       5e-7,  // 1.01e3 m to 10 significant digits
       {"separator blanks", "positions accepted as a uniform"},
       false},
  };
}

class ImportExportStyles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("railid_import_styles");
    const testing::ScriptRun run = testing::RunPythonScript(
        RAILID_SOURCE_DIR "/tests/cli/export_styles.py",
        {kBundled,
         dir_->Path("export"),
         std::to_string(kSamples),
         std::to_string(kFirstPoint),
         std::to_string(kPoints)});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    bundled_ = new Dataset(LoadDatasetFile(kBundled));
    params_ =
        dir_->File("params.json", ReadParamsBlock(testing::ReadFile(kBundled)));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete bundled_;
  }
  // The "params" object of a dataset file as a parameter file.
  static std::string ReadParamsBlock(const std::string& dataset_text) {
    return nlohmann::json::parse(dataset_text).at("params").dump();
  }
  static std::string Export(const std::string& name) {
    return dir_->Path("export/" + name);
  }
  static RunResult Import(const std::string& forces,
                          const std::string& profile,
                          const std::vector<std::string>& flags,
                          const std::string& out) {
    std::vector<std::string> args = {"import",
                                     "--forces",
                                     forces,
                                     "--params",
                                     params_,
                                     "--rate",
                                     "2048",
                                     "--x0",
                                     "1029.321642784093",
                                     "--out",
                                     out};
    if (!profile.empty()) {
      args.push_back("--irregularity");
      args.push_back(profile);
    }
    args.insert(args.end(), flags.begin(), flags.end());
    return RunIdentify(args);
  }

  static TempDir* dir_;
  static Dataset* bundled_;
  static std::string params_;
};

TempDir* ImportExportStyles::dir_ = nullptr;
Dataset* ImportExportStyles::bundled_ = nullptr;
std::string ImportExportStyles::params_;

TEST_F(ImportExportStyles, EachStyleGivesBackTheBundledValues) {
  ASSERT_EQ(bundled_->record.x0, 1029.321642784093);
  const SampledProfile& grid = *bundled_->irregularity;
  for (const Style& style : Styles()) {
    SCOPED_TRACE(style.name);
    const std::string out = dir_->Path(style.name + ".json");
    const RunResult run =
        Import(Export(style.forces), Export(style.profile), style.flags, out);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    for (const std::string& part : style.stderr_parts)
      EXPECT_THAT(run.err, HasSubstr(part));
    DatasetLoadOptions load;
    load.allow_missing_samples = true;
    const Dataset d = LoadDatasetFile(out, load);
    EXPECT_EQ(d.record.sample_rate, bundled_->record.sample_rate);
    EXPECT_EQ(d.record.x0, bundled_->record.x0);
    ASSERT_EQ(d.record.size(), static_cast<std::size_t>(kSamples));
    int missing = 0;
    for (int i = 0; i < 4; ++i) {
      for (int n = 0; n < kSamples; ++n) {
        const double got = d.record.contact_force[i][n];
        const double want = bundled_->record.contact_force[i][n];
        const bool gap =
            style.gaps && ((i == 1 && n == 100) || (i == 2 && n == 200));
        if (gap) {
          EXPECT_TRUE(std::isnan(got)) << "wheel " << i + 1 << " n " << n;
          ++missing;
          continue;
        }
        ASSERT_NEAR(
            got, want, style.force_tolerance + style.force_relative * want)
            << "wheel " << i + 1 << " n " << n;
      }
    }
    EXPECT_EQ(missing, style.gaps ? 2 : 0);
    ASSERT_TRUE(d.irregularity);
    const SampledProfile& p = *d.irregularity;
    ASSERT_EQ(p.values.size(), static_cast<std::size_t>(kPoints));
    const double x_first = grid.x_start + kFirstPoint * grid.dx;
    const double x_last = grid.x_start + (kFirstPoint + kPoints - 1) * grid.dx;
    EXPECT_NEAR(p.x_start, x_first, style.x_tolerance);
    // The grid's end to the precision of two printed positions.
    EXPECT_NEAR(
        p.x_start + (kPoints - 1) * p.dx, x_last, 3.0 * style.x_tolerance);
    for (int j = 0; j < kPoints; ++j) {
      const double want = grid.values[kFirstPoint + j];
      ASSERT_NEAR(p.values[j],
                  want,
                  style.r_tolerance + style.r_relative * std::abs(want) + 1e-18)
          << "point " << j;
    }
  }
}

TEST_F(ImportExportStyles, MissingSamplesAreNullForProfileAndRefusedByFit) {
  const std::string out = dir_->Path("gaps.json");
  const Style a = Styles()[0];
  ASSERT_EQ(Import(Export(a.forces), Export(a.profile), a.flags, out).exit_code,
            0);
  const std::string text = testing::ReadFile(out);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_TRUE(j["record"]["contact_force"][1][100].is_null());
  EXPECT_TRUE(j["record"]["contact_force"][2][200].is_null());
  const RunResult fit = RunIdentify({"fit", out, "-q"});
  EXPECT_EQ(fit.exit_code, 2);
  EXPECT_THAT(fit.err, HasSubstr("/record/contact_force/1/100: null"));
}

TEST_F(ImportExportStyles, ForcesInKiloNewtonsExitTwoNamingTheUnit) {
  const RunResult run =
      Import(Export("mistake_kN.csv"), "", {}, dir_->Path("kN.json"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("mistake_kN.csv: forces look like kN"));
  EXPECT_THAT(run.err, HasSubstr("--force-unit kN"));
  EXPECT_FALSE(std::filesystem::exists(dir_->Path("kN.json")));
  // Declared, it imports; and --no-check lets the mistake through, said so.
  EXPECT_EQ(Import(Export("mistake_kN.csv"),
                   "",
                   {"--force-unit", "kN"},
                   dir_->Path("kN_ok.json"))
                .exit_code,
            0);
  const RunResult forced = Import(Export("mistake_kN.csv"),
                                  "",
                                  {"--no-check"},
                                  dir_->Path("kN_forced.json"));
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_THAT(forced.err, HasSubstr("plausibility checks skipped"));
  EXPECT_THAT(testing::ReadFile(dir_->Path("kN_forced.json")),
              HasSubstr("plausibility checks skipped: --no-check"));
}

TEST_F(ImportExportStyles, ProfileInMillimetresExitsTwoNamingTheUnit) {
  const RunResult run = Import(Export("C_forces.dat"),
                               Export("mistake_mm.csv"),
                               {},
                               dir_->Path("mm.json"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err,
              HasSubstr("mistake_mm.csv: the irregularity looks like mm"));
  EXPECT_THAT(run.err, HasSubstr("--irregularity-unit mm"));
  EXPECT_EQ(Import(Export("C_forces.dat"),
                   Export("mistake_mm.csv"),
                   {"--irregularity-unit", "mm"},
                   dir_->Path("mm_ok.json"))
                .exit_code,
            0);
}

TEST_F(ImportExportStyles, HeaderUnitContradictingTheDeclaredOneIsAnError) {
  // Style A's header says kN; imported as N it is refused before the check.
  const Style a = Styles()[0];
  std::vector<std::string> flags = {
      "--columns", a.flags[1], "--time-unit", "ms"};
  const RunResult run =
      Import(Export(a.forces), "", flags, dir_->Path("h.json"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--force-unit: "));
  EXPECT_THAT(run.err,
              HasSubstr("line 1, column 3: the header \"Radsatz1 [kN]\" "
                        "states kN but the column is read in N"));
}

}  // namespace import_export_styles_test
}  // namespace railid
