// SPDX-License-Identifier: MIT
// tools/plot_record.py: draws a PNG for a valid dataset (with and without an
// irregularity), writes it atomically, and exits 2 on a bad file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"
#include "testing/script_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace plot_record_test {

using ::railid::testing::ReadFile;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kScript =
    std::string(RAILID_SOURCE_DIR) + "/tools/plot_record.py";
const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

using ::railid::testing::ScriptRun;

// Runs /usr/bin/python3 tools/plot_record.py `args`.
ScriptRun RunScript(const std::vector<std::string>& args) {
  return ::railid::testing::RunPythonScript(kScript, args);
}

// Manchester coach at 50 m/s, 1 s at 512 Hz of sinusoidal forces, and a
// harmonic profile over [-20, 80] m (the wheels span [-10.78, 60.78] m).
Dataset SmallDataset(bool with_irregularity) {
  Dataset d;
  d.description = "plot_record test";
  d.params = LoadParametersFile(std::string(RAILID_SOURCE_DIR) +
                                "/datasets/params/manchester_ballasted.json");
  d.record.sample_rate = 512.0;
  d.record.x0 = 0.0;
  for (int i = 0; i < 4; ++i) {
    for (int n = 0; n < 513; ++n) {
      const double t = n / d.record.sample_rate;
      d.record.contact_force[i].push_back(
          8.9e4 + 2e3 * std::sin(2.0 * M_PI * 23.0 * t + i) +
          3e2 * std::sin(2.0 * M_PI * 140.0 * t));
    }
  }
  if (with_irregularity) {
    SampledProfile profile{-20.0, 0.05, {}};
    for (int j = 0; j <= 2000; ++j) {
      profile.values.push_back(5e-4 * std::sin(2.0 * M_PI * j * 0.05 / 2.2));
    }
    d.irregularity = profile;
  }
  d.fit = FitSettings{{"s", "sH"}, {}, std::array<double, 2>{2.0, 200.0}};
  return d;
}

void ExpectPng(const std::string& path) {
  const std::string png = ReadFile(path);
  ASSERT_GT(png.size(), kPngSignature.size());
  EXPECT_EQ(png.substr(0, kPngSignature.size()), kPngSignature);
}

TEST(PlotRecord, DrawsDatasetWithIrregularity) {
  const TempDir dir("railid_plot");
  const std::string dataset =
      dir.File("d.json", DatasetToJson(SmallDataset(true)).dump());
  // The file is a valid dataset for the C++ loader too.
  EXPECT_NO_THROW(LoadDatasetFile(dataset));
  const ScriptRun run = RunScript({dataset, "--out", dir.Path("fig.png")});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  ExpectPng(dir.Path("fig.png"));
  // Written atomically: no temporary file left beside it.
  EXPECT_EQ(dir.Listing(), (std::set<std::string>{"d.json", "fig.png"}));
}

TEST(PlotRecord, DrawsDatasetWithoutIrregularityAndBand) {
  const TempDir dir("railid_plot");
  const std::string dataset =
      dir.File("d.json", DatasetToJson(SmallDataset(false)).dump());
  const ScriptRun run =
      RunScript({dataset, "--out", dir.Path("fig.png"), "--band", "5,200"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  ExpectPng(dir.Path("fig.png"));
}

TEST(PlotRecord, BadFileExitsWithCode2) {
  const TempDir dir("railid_plot");
  const struct {
    std::string contents;
    std::string message;
  } cases[] = {
      {"{\"format\": \"railid-static/1\"}", "/format"},
      {"{\"format\": ", "not a JSON document"},
      {"[1, 2]", "expected a JSON object"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.contents);
    const std::string bad = dir.File("bad.json", c.contents);
    const ScriptRun run = RunScript({bad, "--out", dir.Path("fig.png")});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_THAT(run.err, HasSubstr(c.message));
  }
  // Channels of unequal length.
  Dataset d = SmallDataset(true);
  std::string text = DatasetToJson(d).dump();
  const std::size_t second = text.find("],[");
  ASSERT_NE(second, std::string::npos);
  const std::size_t comma = text.find(',', second + 3);
  text.erase(second + 3, comma + 1 - (second + 3));  // drop one sample
  const ScriptRun run =
      RunScript({dir.File("short.json", text), "--out", dir.Path("fig.png")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("/record/contact_force/1"));
  // A missing file and a bad --band.
  EXPECT_EQ(
      RunScript({dir.Path("none.json"), "--out", dir.Path("f.png")}).exit_code,
      2);
  const std::string good =
      dir.File("good.json", DatasetToJson(SmallDataset(true)).dump());
  const ScriptRun band =
      RunScript({good, "--out", dir.Path("f.png"), "--band", "9,3"});
  EXPECT_EQ(band.exit_code, 2);
  EXPECT_THAT(band.err, HasSubstr("--band"));
  // Nothing was written.
  EXPECT_EQ(dir.Listing(),
            (std::set<std::string>{"bad.json", "short.json", "good.json"}));
}

}  // namespace plot_record_test
}  // namespace railid
