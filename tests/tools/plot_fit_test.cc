// SPDX-License-Identifier: MIT
// tools/plot_fit.py: `identify fit --plot DIR` (the real binary) draws every
// figure; the script alone draws hand-made results (with and without an
// irregularity, empty cost history, undefined correlations), writes
// atomically, and exits 2 on bad input without writing anything.
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"
#include "testing/cli_runner.h"
#include "testing/script_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace plot_fit_test {

using nlohmann::ordered_json;
using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kScript =
    std::string(RAILID_SOURCE_DIR) + "/tools/plot_fit.py";
const std::string kManchester =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";
const std::string kPngSignature = "\x89PNG\r\n\x1a\n";
const std::set<std::string> kFigures = {"forces_time.png",
                                        "forces_spectrum.png",
                                        "transfer.png",
                                        "cost_history.png",
                                        "correlation.png"};

using ::railid::testing::ScriptRun;

// Runs /usr/bin/python3 tools/plot_fit.py `args`.
ScriptRun RunScript(const std::vector<std::string>& args) {
  return ::railid::testing::RunPythonScript(kScript, args);
}

void ExpectFigures(const std::string& folder) {
  for (const std::string& name : kFigures) {
    SCOPED_TRACE(name);
    const std::string png = ReadFile(folder + "/" + name);
    ASSERT_GT(png.size(), kPngSignature.size());
    EXPECT_EQ(png.substr(0, kPngSignature.size()), kPngSignature);
  }
}

std::set<std::string> Listing(const std::string& folder) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

// ---------------------------------------------------------------------------
// Through `identify fit --plot`.

TEST(PlotFit, IdentifyFitPlotWritesEveryFigure) {
  const TempDir dir("railid_plot_fit");
  IrregularitySpec spec;
  spec.components.push_back(HarmonicComponent{1e-3, 2.2, 0.0});
  spec.components.push_back(HarmonicComponent{2e-4, 0.45, 1.0});
  SimulateOptions o;
  o.duration = 1.0;
  o.sample_rate = 512.0;
  o.noise_relative = 0.02;
  o.description = "plot_fit test";
  const Dataset d =
      Simulate(LoadParametersFile(kManchester), kManchester, spec, "", o)
          .dataset;
  const std::string dataset = dir.File("d.json", DatasetToJson(d).dump());
  const std::string plots = dir.Path("plots");
  const RunResult run = RunIdentify({"fit",
                                     dataset,
                                     "--free",
                                     "s",
                                     "--method",
                                     "local",
                                     "--start",
                                     "s=1.3e8",
                                     "--plot",
                                     plots,
                                     "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::set<std::string> expected = kFigures;
  expected.insert("fit.json");
  expected.insert("model.json");
  EXPECT_EQ(Listing(plots), expected);  // no temporary files left
  ExpectFigures(plots);
}

// ---------------------------------------------------------------------------
// The script alone, on hand-made inputs.

// Manchester coach at 50 m/s, 2 s at 256 Hz of sinusoidal forces and, if
// asked, a harmonic profile over [-20, 140] m.
Dataset SmallDataset(bool with_irregularity) {
  Dataset d;
  d.description = "plot_fit test";
  d.params = LoadParametersFile(kManchester);
  d.record.sample_rate = 256.0;
  d.record.x0 = 0.0;
  for (int i = 0; i < 4; ++i) {
    for (int n = 0; n < 513; ++n) {
      const double t = n / d.record.sample_rate;
      d.record.contact_force[i].push_back(
          8.9e4 + 2e3 * std::sin(2.0 * M_PI * 23.0 * t + i) +
          3e2 * std::sin(2.0 * M_PI * 71.0 * t) + 50.0 * std::cos(1.7 * n * n));
    }
  }
  if (with_irregularity) {
    SampledProfile profile{-20.0, 0.05, {}};
    for (int j = 0; j <= 3200; ++j) {
      profile.values.push_back(5e-4 * std::sin(2.0 * M_PI * j * 0.05 / 2.2) +
                               1e-5 * std::cos(0.37 * j * j));
    }
    d.irregularity = profile;
  }
  return d;
}

ordered_json FitResult() {
  return ordered_json::parse(R"({
    "format": "railid-fit/1",
    "dataset": "d.json",
    "parameters": ["s", "sH"],
    "units": {"s": "N/m^2", "sH": "N/m"},
    "estimates": {"s": 9.3e7, "sH": 2.3e9},
    "std_error": {"s": 1.2e6, "sH": null},
    "correlation": [[1.0, null], [null, 1.0]],
    "identifiable": {"s": true, "sH": false},
    "truth": {"s": 9.4e7},
    "cost": 12.5, "sigma": 3.1, "method": "local",
    "termination": "CONVERGENCE", "iterations": 3, "evaluations": 4,
    "fit_quality": {"nrmse_time": [0.01, 0.02, 0.03, null],
                    "band_hz": [2, 100], "lead_in_s": 0.5},
    "cost_history": [1e6, 2e3, 15.0, 12.5]
  })");
}

ordered_json ModelFor(const Dataset& d, double scale) {
  ordered_json model;
  model["format"] = "railid-fit-model/1";
  model["sample_rate"] = d.record.sample_rate;
  ordered_json forces = ordered_json::array();
  for (const std::vector<double>& channel : d.record.contact_force) {
    std::vector<double> scaled;
    for (double x : channel) scaled.push_back(scale * x);
    forces.push_back(scaled);
  }
  model["contact_force"] = forces;
  return model;
}

TEST(PlotFit, ScriptDrawsHandMadeResults) {
  for (const bool with_irregularity : {true, false}) {
    SCOPED_TRACE(with_irregularity);
    const TempDir dir("railid_plot_fit");
    const Dataset d = SmallDataset(with_irregularity);
    const std::string dataset = dir.File("d.json", DatasetToJson(d).dump());
    EXPECT_NO_THROW(LoadDatasetFile(dataset));
    ordered_json fit = FitResult();
    if (!with_irregularity) fit["cost_history"] = ordered_json::array();
    const std::string fit_path = dir.File("fit.json", fit.dump(2));
    dir.File("model.json", ModelFor(d, 0.98).dump());
    const ScriptRun run =
        RunScript({dataset, fit_path, "--out", dir.Path("out")});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(Listing(dir.Path("out")), kFigures);
    ExpectFigures(dir.Path("out"));
  }
}

TEST(PlotFit, BadInputExitsTwoAndWritesNothing) {
  const Dataset d = SmallDataset(true);
  const std::string good_dataset = DatasetToJson(d).dump();
  const std::string good_fit = FitResult().dump();
  const std::string good_model = ModelFor(d, 1.0).dump();
  ordered_json short_model = ModelFor(d, 1.0);
  for (auto& channel : short_model["contact_force"])
    channel.erase(channel.size() - 1);
  ordered_json other_rate = ModelFor(d, 1.0);
  other_rate["sample_rate"] = 512.0;
  ordered_json bad_correlation = FitResult();
  bad_correlation["correlation"] = ordered_json::parse("[[1.0, 0.5]]");
  ordered_json no_band = FitResult();
  no_band["fit_quality"].erase("band_hz");
  ordered_json bad_estimate = FitResult();
  bad_estimate["estimates"]["sH"] = "large";
  const struct {
    std::string name;
    std::string dataset, fit, model;  // "" model: no model.json
    std::string message;
  } cases[] = {
      {"no model.json", good_dataset, good_fit, "", "model.json: cannot read"},
      {"fit not JSON",
       good_dataset,
       "{\"format\": ",
       good_model,
       "not a JSON document"},
      {"fit wrong format",
       good_dataset,
       good_dataset,
       good_model,
       "/format: the format is \"railid-dataset/1\": expected "
       "\"railid-fit/1\""},
      {"dataset wrong format",
       good_fit,
       good_fit,
       good_model,
       "expected \"railid-dataset/1\""},
      {"model too short",
       good_dataset,
       good_fit,
       short_model.dump(),
       "model.json: /contact_force: 512 samples per wheel but the dataset has "
       "513"},
      {"model other rate",
       good_dataset,
       good_fit,
       other_rate.dump(),
       "/sample_rate"},
      {"correlation shape",
       good_dataset,
       bad_correlation.dump(),
       good_model,
       "/correlation"},
      {"no band",
       good_dataset,
       no_band.dump(),
       good_model,
       "/fit_quality/band_hz: missing key"},
      {"bad estimate",
       good_dataset,
       bad_estimate.dump(),
       good_model,
       "/estimates/sH: \"large\" is not a number"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const TempDir dir("railid_plot_fit");
    const std::string dataset = dir.File("d.json", c.dataset);
    const std::string fit = dir.File("fit.json", c.fit);
    if (!c.model.empty()) dir.File("model.json", c.model);
    const ScriptRun run = RunScript({dataset, fit, "--out", dir.Path("out")});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_THAT(run.err, HasSubstr(c.message));
    EXPECT_EQ(dir.Listing().count("out"), 0u);  // not even the folder
  }
  // A missing dataset, --out naming a file, and no --out at all.
  const TempDir dir("railid_plot_fit");
  const std::string dataset = dir.File("d.json", good_dataset);
  const std::string fit = dir.File("fit.json", good_fit);
  dir.File("model.json", good_model);
  EXPECT_EQ(RunScript({dir.Path("none.json"), fit, "--out", dir.Path("out")})
                .exit_code,
            2);
  const ScriptRun file_out = RunScript({dataset, fit, "--out", dataset});
  EXPECT_EQ(file_out.exit_code, 2);
  EXPECT_THAT(file_out.err, HasSubstr("not a folder"));
  EXPECT_EQ(RunScript({dataset, fit}).exit_code, 2);
  EXPECT_EQ(dir.Listing(),
            (std::set<std::string>{"d.json", "fit.json", "model.json"}));
  EXPECT_EQ(ReadFile(dataset), good_dataset);
}

}  // namespace plot_fit_test
}  // namespace railid
