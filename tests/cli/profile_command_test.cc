// SPDX-License-Identifier: MIT
// `identify profile` through the real binary: -j 1 and -j 2 give the same
// bytes (and estimates near the synthetic truth), bad windows (a burst of
// null samples, a channel dropout) are marked with their reason while the
// run continues and the other windows match the clean run, `identify fit`
// still rejects null samples, and bad options exit with code 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "railid/io/dataset_json.h"
#include "testing/cli_runner.h"
#include "testing/script_runner.h"
#include "testing/synthetic_dataset.h"
#include "testing/test_util.h"

namespace railid {
namespace profile_command_test {

using nlohmann::json;
using ::testing::HasSubstr;

// Estimates of a window must match the synthetic truth (exact engine, the
// model the fit uses, 2 % noise on 100 m windows): standard errors of s are
// ~0.1 %, so 2 % is many of them.
constexpr double kTruthTolerance = 0.02;
// Two converged fits of the same window from different starts (the clean
// run's warm start and the dataset's values after a bad window) agree to
// the fit's stopping tolerance, ~1e-6 relative.
constexpr double kRestartTolerance = 1e-4;

// 12 s at 256 Hz, 50 m/s: 600 m of track, 11 windows of 100 m every 50 m.
class ProfileCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir("railid_profile");
    Dataset d = [] {
      IrregularitySpec spec;
      SpectrumComponent german;
      german.spectrum = IrregularitySpectrum::kGermanLow;
      spec.components.push_back(german);
      SimulateOptions o;
      o.duration = 12.0;
      o.sample_rate = 256.0;
      o.noise_relative = 0.02;
      return Simulate(testing::SyntheticTruth(), "P.json", spec, "", o).dataset;
    }();
    x0_ = d.record.x0;
    json_ = new nlohmann::ordered_json(DatasetToJson(d));
    clean_ = dir_->File("clean.json", json_->dump());
  }
  static void TearDownTestSuite() {
    delete json_;
    delete dir_;
  }
  static json Run(const std::vector<std::string>& extra,
                  const std::string& dataset,
                  std::string* raw = nullptr) {
    std::vector<std::string> args = {
        "profile", dataset, "--free", "s,k", "--chain", "3"};
    args.insert(args.end(), extra.begin(), extra.end());
    const testing::RunResult r = testing::RunIdentify(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (raw) *raw = r.out;
    return json::parse(r.out);
  }

  static testing::TempDir* dir_;
  static nlohmann::ordered_json* json_;
  static std::string clean_;
  static double x0_;
};

testing::TempDir* ProfileCommand::dir_ = nullptr;
nlohmann::ordered_json* ProfileCommand::json_ = nullptr;
std::string ProfileCommand::clean_;
double ProfileCommand::x0_ = 0.0;

TEST_F(ProfileCommand, TwoThreadsGiveTheSameBytesAsOne) {
  std::string one, two;
  const json a = Run({"-j", "1"}, clean_, &one);
  Run({"-j", "2"}, clean_, &two);
  EXPECT_EQ(one, two);
  EXPECT_EQ(a["format"], "railid-line-profile/1");
  ASSERT_EQ(a["windows"].size(), 11u);
  EXPECT_EQ(a["summary"]["ok"], 11);
  const double truth_s = testing::SyntheticTruth().track.s;
  for (std::size_t k = 0; k < 11; ++k) {
    const json& w = a["windows"][k];
    EXPECT_DOUBLE_EQ(w["x_start"].get<double>(), x0_ + 50.0 * k);
    EXPECT_DOUBLE_EQ(w["x_end"].get<double>(), x0_ + 50.0 * k + 100.0);
    EXPECT_EQ(w["samples"], 512);  // 100 m at 5.12 samples per metre
    EXPECT_NEAR(
        w["estimates"]["s"].get<double>() / truth_s, 1.0, kTruthTolerance)
        << k;
    const double lo = w["ci95"]["s"][0], hi = w["ci95"]["s"][1];
    EXPECT_LT(lo, w["estimates"]["s"].get<double>());
    EXPECT_GT(hi, w["estimates"]["s"].get<double>());
  }
  // The partial tail: 600 m - 11 windows ending at 600 m.
  EXPECT_NEAR(a["dropped_tail_m"].get<double>(), 0.0, 1e-9);
}

TEST_F(ProfileCommand, BadWindowsAreMarkedAndTheRestIsKept) {
  nlohmann::ordered_json bad = *json_;
  // 5.12 samples per metre: a null burst on wheel 2 at x0 + 120..125 m
  // (windows 1 and 2), wheel 3 reads 0 N over x0 + 480..490 m (windows 8
  // and 9).
  for (int n = 614; n < 640; ++n)
    bad["record"]["contact_force"][1][n] = nullptr;
  for (int n = 2458; n < 2509; ++n) bad["record"]["contact_force"][2][n] = 0.0;
  const std::string path = dir_->File("bad.json", bad.dump());
  const json clean = Run({}, clean_);
  const json b = Run({}, path);
  ASSERT_EQ(b["windows"].size(), 11u);
  EXPECT_EQ(b["summary"]["bad_data"], 4);
  EXPECT_EQ(b["summary"]["ok"], 7);
  for (int k : {1, 2}) {
    EXPECT_EQ(b["windows"][k]["status"], "bad_data");
    EXPECT_THAT(b["windows"][k]["reason"].get<std::string>(),
                HasSubstr("wheel 2: 26 missing (null or non-finite) samples, "
                          "the first at t = 2.39844 s"));
  }
  for (int k : {8, 9}) {
    EXPECT_EQ(b["windows"][k]["status"], "bad_data");
    EXPECT_THAT(b["windows"][k]["reason"].get<std::string>(),
                HasSubstr("wheel 3: dropout, 16 or more equal samples (0 N)"));
  }
  for (int k : {0, 3, 4, 5, 6, 7, 10}) {
    const json& w = b["windows"][k];
    ASSERT_EQ(w["status"], "ok") << k;
    // Chains {3, 4, 5} and {6, 7, 8} start as in the clean run: identical.
    if (k >= 3 && k <= 7) {
      EXPECT_EQ(w.dump(), clean["windows"][k].dump()) << k;
    }
    for (const char* name : {"s", "k"}) {
      EXPECT_NEAR(w["estimates"][name].get<double>() /
                      clean["windows"][k]["estimates"][name].get<double>(),
                  1.0,
                  kRestartTolerance)
          << k << " " << name;
    }
  }
  // Window 10 follows the bad window 9 in its chain: it starts from the
  // dataset's values, not from a bad window.
  EXPECT_EQ(b["windows"][10]["start"]["s"].get<double>(),
            testing::SyntheticTruth().track.s);
  // `identify fit` keeps rejecting null samples.
  const testing::RunResult fit = testing::RunIdentify({"fit", path});
  EXPECT_EQ(fit.exit_code, 2);
  EXPECT_THAT(fit.err,
              HasSubstr("/record/contact_force/1/614: null is not a "
                        "valid wheel 2 contact force"));
}

TEST_F(ProfileCommand, PlotDrawsTheProfileAndRefusesOtherFormats) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  const std::string out = dir_->Path("plot");
  const testing::RunResult r = testing::RunIdentify({"profile",
                                                     clean_,
                                                     "--free",
                                                     "s",
                                                     "--window",
                                                     "200",
                                                     "--step",
                                                     "200",
                                                     "--plot",
                                                     out,
                                                     "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = testing::ReadFile(out + "/profile.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(json::parse(testing::ReadFile(out + "/profile.json"))["format"],
            "railid-line-profile/1");
  const std::string refused = dir_->Path("refused");
  const testing::ScriptRun bad = testing::RunPythonScript(
      RAILID_SOURCE_DIR "/tools/plot_profile.py", {clean_, "--out", refused});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("expected a railid-line-profile/1 file"));
  EXPECT_FALSE(std::filesystem::exists(refused));
}

TEST_F(ProfileCommand, BadOptionsExitTwoWithTheOptionNamed) {
  const struct {
    std::vector<std::string> args;
    const char* text;
  } cases[] = {
      {{"--window", "0"}, "--window: 0 m: expected a window length > 0 m"},
      {{"--window", "-10"}, "--window: -10 m"},
      {{"--step", "150"}, "--step: 150 m is longer than the window (100 m)"},
      {{"--free", "s,q"},
       "--free: \"q\" is not one of the 43 paper parameters"},
      {{"--chain", "0"}, "--chain"},
      {{"-j", "0"}, "-j"},
      {{"--method", "best"}, "--method"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"profile", clean_};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const testing::RunResult r = testing::RunIdentify(args);
    EXPECT_EQ(r.exit_code, 2) << c.args[0];
    EXPECT_THAT(r.err, HasSubstr(c.text)) << c.args[0];
    EXPECT_EQ(r.out, "");
  }
}

}  // namespace profile_command_test
}  // namespace railid
