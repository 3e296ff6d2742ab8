// SPDX-License-Identifier: MIT
// Issue 17, until the layered track reaches the engines: every command that
// receives a parameter set with track.foundation.model = two_layer (or
// three_layer) refuses it with exit code 2 and a message naming the engine,
// before any work and without writing --out; none silently uses s, k.

// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on; tests build many json literals.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "testing/cli_runner.h"
#include "testing/layered_fixtures.h"
#include "testing/test_util.h"

namespace layered_foundation_test {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;
using ::testing::HasSubstr;

const std::string kSource = RAILID_SOURCE_DIR;
const std::string kParams =
    kSource + "/datasets/params/manchester_ballasted.json";
const std::string kIrregularity =
    kSource + "/datasets/irregularity/german_low_rough.json";

// The Manchester set's track on the published layered track.
ordered_json LayeredTrack(const std::string& model) {
  return railid::testing::LayeredTrackJson(
      ordered_json::parse(ReadFile(kParams))["track"], model);
}

class LayeredRefusal : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    dir_ = std::make_unique<TempDir>("railid_layered");
    ordered_json p = ordered_json::parse(ReadFile(kParams));
    p["track"] = LayeredTrack(GetParam());
    params_ = Write("layered.json", p.dump(1));
    const RunResult sim = RunIdentify({"simulate",
                                       "-q",
                                       "--params",
                                       kParams,
                                       "--irregularity",
                                       kIrregularity,
                                       "--duration",
                                       "0.5",
                                       "--rate",
                                       "256",
                                       "--free",
                                       "s,k"});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    ordered_json d = ordered_json::parse(sim.out);
    d["params"]["track"] = LayeredTrack(GetParam());
    dataset_ = Write("layered_dataset.json", d.dump());
    ordered_json study = ordered_json::parse(ReadFile(
        kSource + "/datasets/studies/manchester_damping_stability.json"));
    study["params"] = "layered.json";
    study_ = Write("layered_study.json", study.dump(1));
    initial_ = Write("ic.json",
                     R"({"format": "railid-initial/1",
                         "displacement": {"z03": 0.01}})");
  }

  std::string Write(const std::string& name, const std::string& text) {
    return dir_->File(name, text);
  }

  // Runs `args` + --out and checks the refusal for `engine`.
  void ExpectRefused(std::vector<std::string> args, const std::string& engine) {
    const std::string out = dir_->Path("out.json");
    args.push_back("--out");
    args.push_back(out);
    const RunResult r = RunIdentify(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_THAT(
        r.err,
        HasSubstr("track.foundation.model = " + GetParam() + ": the " + engine +
                  " engine supports only winkler so far (issue 17)"))
        << args[0];
    EXPECT_THAT(r.err, HasSubstr("/track/foundation/model")) << args[0];
    EXPECT_EQ(r.out, "") << args[0];
    EXPECT_FALSE(fs::exists(out)) << args[0];
  }

  std::unique_ptr<TempDir> dir_;
  std::string params_, dataset_, study_, initial_;
};

TEST_P(LayeredRefusal, EveryEngineRefusesALayeredTrack) {
  ExpectRefused({"static", "--params", params_}, "static solution");
  ExpectRefused({"modes", "--params", params_, "--fmax", "3"},
                "spectrum (modes)");
  ExpectRefused(
      {"stability", "--params", params_, "--vmin", "10", "--vmax", "20"},
      "stability");
  ExpectRefused({"free",
                 "--params",
                 params_,
                 "--initial",
                 initial_,
                 "--duration",
                 "0.1",
                 "--rate",
                 "100"},
                "free-response");
  ExpectRefused({"frf", "--params", params_, "--freq", "10"}, "FRF");
  ExpectRefused({"simulate",
                 "--params",
                 params_,
                 "--irregularity",
                 kIrregularity,
                 "--duration",
                 "0.5",
                 "--rate",
                 "256"},
                "simulate (exact and fe)");
  ExpectRefused({"simulate",
                 "--params",
                 params_,
                 "--irregularity",
                 kIrregularity,
                 "--engine",
                 "fe",
                 "--duration",
                 "0.5",
                 "--rate",
                 "256"},
                "simulate (exact and fe)");
  ExpectRefused({"fit", dataset_}, "fit");
  ExpectRefused({"profile", dataset_, "--free", "s_pad"}, "profile");
  ExpectRefused({"tune", study_}, "design-study");
  ExpectRefused({"sweep", study_, "--grid", "primary_k=3"}, "design-study");
}

// import only packages a record: it takes a layered parameter set (its
// plausibility check uses the weight, which needs no track), and the fit of
// the imported dataset is then refused like any other.
TEST_P(LayeredRefusal, ImportKeepsTheFoundationAndFitRefusesIt) {
  const ordered_json d = ordered_json::parse(ReadFile(dataset_));
  std::string csv = "F1,F2,F3,F4\n";
  const auto& f = d["record"]["contact_force"];
  for (std::size_t i = 0; i < f[0].size(); ++i) {
    for (int j = 0; j < 4; ++j) {
      csv += (j ? "," : "") + f[j][i].dump();
    }
    csv += "\n";
  }
  const std::string forces = Write("forces.csv", csv);
  const std::string imported = dir_->Path("imported.json");
  const RunResult r = RunIdentify({"import",
                                   "--forces",
                                   forces,
                                   "--params",
                                   params_,
                                   "--rate",
                                   "256",
                                   "--x0",
                                   d["record"]["x0"].dump(),
                                   "--out",
                                   imported});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ordered_json out = ordered_json::parse(ReadFile(imported));
  EXPECT_EQ(out["params"]["track"]["foundation"]["model"], GetParam());
  EXPECT_FALSE(out["params"]["track"].contains("s"));
  ExpectRefused({"fit", imported}, "fit");
}

INSTANTIATE_TEST_SUITE_P(Models,
                         LayeredRefusal,
                         ::testing::Values("two_layer", "three_layer"));

}  // namespace layered_foundation_test
