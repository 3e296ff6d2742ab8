// SPDX-License-Identifier: MIT
// `identify import` through the real binary: a simulated dataset exported to
// CSV (forces with a time column, the irregularity grid) comes back bit for
// bit; bad inputs exit 2 naming the file, line and column, writing nothing.
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"
#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace import_command_test {

using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kManchester =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";

// Manchester coach, 0.5 s at 512 Hz over two harmonics, 1 % noise.
Dataset Simulated() {
  IrregularitySpec spec;
  spec.components.push_back(HarmonicComponent{1e-3, 2.2, 0.3});
  spec.components.push_back(HarmonicComponent{2e-4, 0.37, 0.0});
  SimulateOptions o;
  o.duration = 0.5;
  o.sample_rate = 512.0;
  o.noise_relative = 0.01;
  return Simulate(LoadParametersFile(kManchester), kManchester, spec, "", o)
      .dataset;
}

std::string Shortest(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string ForcesCsv(const ForceRecord& r, bool with_time) {
  std::string text = "# exported by import_command_test\n";
  text +=
      with_time ? "t [s],F1 [N],F2 [N],F3 [N],F4 [N]\r\n" : "F1,F2,F3,F4\r\n";
  for (std::size_t n = 0; n < r.size(); ++n) {
    if (with_time) text += Shortest(n / r.sample_rate) + ",";
    for (int i = 0; i < 4; ++i) {
      text += Shortest(r.contact_force[i][n]) + (i < 3 ? "," : "\r\n");
    }
  }
  return text;
}

std::string ProfileCsv(const SampledProfile& p) {
  std::string text = "x [m],r [m]\n";
  for (std::size_t j = 0; j < p.values.size(); ++j) {
    text += Shortest(p.x_start + j * p.dx) + "," + Shortest(p.values[j]) + "\n";
  }
  return text;
}

TEST(IdentifyImport, RoundTripOfASimulatedDatasetIsExact) {
  const TempDir dir("railid_import");
  const Dataset original = Simulated();
  ASSERT_TRUE(original.irregularity);
  const std::string forces =
      dir.File("f.csv", ForcesCsv(original.record, true));
  const std::string profile =
      dir.File("r.csv", ProfileCsv(*original.irregularity));
  const RunResult run = RunIdentify({"import",
                                     "--forces",
                                     forces,
                                     "--params",
                                     kManchester,
                                     "--irregularity",
                                     profile,
                                     "--rate",
                                     Shortest(original.record.sample_rate),
                                     "--x0",
                                     Shortest(original.record.x0),
                                     "--description",
                                     "round trip",
                                     "--out",
                                     dir.Path("d.json")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_THAT(run.err, HasSubstr("256 samples per wheel at 512 Hz"));
  const Dataset imported = LoadDatasetFile(dir.Path("d.json"));
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(imported.record.contact_force[i],
              original.record.contact_force[i])
        << "wheel " << i + 1;
  }
  EXPECT_EQ(imported.record.sample_rate, original.record.sample_rate);
  EXPECT_EQ(imported.record.x0, original.record.x0);
  ASSERT_TRUE(imported.irregularity);
  EXPECT_EQ(imported.irregularity->x_start, original.irregularity->x_start);
  EXPECT_EQ(imported.irregularity->dx, original.irregularity->dx);
  EXPECT_EQ(imported.irregularity->values, original.irregularity->values);
  EXPECT_EQ(ParametersToJson(imported.params),
            ParametersToJson(original.params));
  // The whole file: the original less its truth, fit and generator blocks.
  Dataset expected = original;
  expected.description = "round trip";
  expected.truth.clear();
  expected.fit.reset();
  expected.generator.reset();
  EXPECT_EQ(ReadFile(dir.Path("d.json")),
            DatasetToJson(expected).dump() + "\n");
}

TEST(IdentifyImport, InterpolationFlagIsDeclaredInTheDataset) {
  const TempDir dir("railid_import");
  const Dataset original = Simulated();
  const std::string forces =
      dir.File("f.csv", ForcesCsv(original.record, true));
  const std::string profile =
      dir.File("r.csv", ProfileCsv(*original.irregularity));
  const auto run = [&](const std::string& interpolation) {
    return RunIdentify({"import",
                        "--forces",
                        forces,
                        "--params",
                        kManchester,
                        "--irregularity",
                        profile,
                        "--rate",
                        Shortest(original.record.sample_rate),
                        "--x0",
                        Shortest(original.record.x0),
                        "--interpolation",
                        interpolation,
                        "--out",
                        dir.Path("d.json")});
  };
  const RunResult band = run("bandlimited");
  ASSERT_EQ(band.exit_code, 0) << band.err;
  EXPECT_THAT(band.err, HasSubstr("read bandlimited"));
  EXPECT_THAT(ReadFile(dir.Path("d.json")),
              HasSubstr("\"interpolation\":\"bandlimited\""));
  EXPECT_EQ(LoadDatasetFile(dir.Path("d.json")).irregularity->interpolation,
            ProfileInterpolation::kBandLimited);
  const RunResult bad = run("sinc");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--interpolation"));
  EXPECT_THAT(bad.err, HasSubstr("\"bandlimited\""));
}

TEST(IdentifyImport, WithoutTimeColumnOrIrregularityToStdout) {
  const TempDir dir("railid_import");
  const Dataset original = Simulated();
  const std::string forces =
      dir.File("f.csv", ForcesCsv(original.record, false));
  const RunResult run = RunIdentify({"import",
                                     "--forces",
                                     forces,
                                     "--params",
                                     kManchester,
                                     "--rate",
                                     "512",
                                     "--x0",
                                     "-3.5"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("no irregularity"));
  const Dataset imported =
      DatasetFromJson(nlohmann::json::parse(run.out), "stdout");
  EXPECT_FALSE(imported.irregularity);
  EXPECT_EQ(imported.record.x0, -3.5);
  EXPECT_EQ(imported.record.contact_force[3], original.record.contact_force[3]);
  EXPECT_THAT(imported.description, HasSubstr("identify import"));
}

struct BadCase {
  std::string name;
  std::string forces;   // contents of f.csv
  std::string profile;  // contents of r.csv ("" = no --irregularity)
  std::vector<std::string> extra;
  std::vector<std::string> message;  // parts of stderr
};

TEST(IdentifyImport, BadInputExitsTwoAndWritesNothing) {
  const Dataset original = Simulated();
  const std::string good_forces = ForcesCsv(original.record, true);
  const std::string good_profile = ProfileCsv(*original.irregularity);
  std::string bad_cell = good_forces;
  bad_cell.replace(bad_cell.find("\r\n", bad_cell.find("t [s]")) + 2, 1, "x");
  // A profile that ends 1 m before the leading wheel's last position.
  SampledProfile short_profile = *original.irregularity;
  const double need_end = original.record.x0 +
                          original.params.v * original.record.duration() +
                          Derive(original.params).L[0];
  while (short_profile.x_end() > need_end - 1.0)
    short_profile.values.pop_back();
  std::string uneven = "x,r\n0,0\n1,0\n2.5,0\n";
  const BadCase cases[] = {
      {"bad cell", bad_cell, "", {}, {"f.csv: line 3, column 1", "\"x"}},
      {"bad rate",
       good_forces,
       "",
       {"--rate", "500"},
       {"f.csv: line 4, column 1", "--rate 500 Hz"}},
      {"short profile",
       good_forces,
       ProfileCsv(short_profile),
       {},
       {"r.csv: ", "short at the end"}},
      {"uneven profile",
       good_forces,
       uneven,
       {},
       {"r.csv: line 4, column 1", "uniform grid"}},
      {"zero rate", good_forces, "", {"--rate", "0"}, {"--rate"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    const TempDir dir("railid_import");
    std::vector<std::string> args = {"import",
                                     "--forces",
                                     dir.File("f.csv", c.forces),
                                     "--params",
                                     kManchester,
                                     "--x0",
                                     Shortest(original.record.x0),
                                     "--out",
                                     dir.Path("d.json")};
    if (!c.profile.empty()) {
      args.push_back("--irregularity");
      args.push_back(dir.File("r.csv", c.profile));
    }
    bool rate_given = false;
    for (const std::string& e : c.extra) rate_given |= e == "--rate";
    if (!rate_given) {
      args.push_back("--rate");
      args.push_back("512");
    }
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const RunResult run = RunIdentify(args);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(run.out, "");
    for (const std::string& part : c.message)
      EXPECT_THAT(run.err, HasSubstr(part));
    EXPECT_EQ(dir.Listing().count("d.json"), 0u);
  }
}

TEST(IdentifyImport, RefusesToOverwriteAnInput) {
  const TempDir dir("railid_import");
  const std::string forces = dir.File("f.csv", "1,2,3,4\n5,6,7,8\n");
  const RunResult run = RunIdentify({"import",
                                     "--forces",
                                     forces,
                                     "--params",
                                     kManchester,
                                     "--rate",
                                     "100",
                                     "--x0",
                                     "0",
                                     "--out",
                                     forces});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--out"));
  EXPECT_EQ(ReadFile(forces), "1,2,3,4\n5,6,7,8\n");
}

TEST(IdentifyImport, MissingRequiredOptionExitsTwo) {
  const RunResult run = RunIdentify({"import", "--params", kManchester});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--forces"));
}

}  // namespace import_command_test
}  // namespace railid
