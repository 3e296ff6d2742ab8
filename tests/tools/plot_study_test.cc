// SPDX-License-Identifier: MIT
// tools/plot_study.py: `identify sweep --plot` and `identify tune --plot`
// (the real binary) draw their figures; the script rejects a file of another
// format with exit code 2 and writes nothing. Skipped when /usr/bin/python3
// has no matplotlib.
// GCC 12 raises false -Warray-bounds inside nlohmann::json's constructors
// when JSON_DIAGNOSTICS is on.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "testing/cli_runner.h"
#include "testing/script_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace plot_study_test {

using ::railid::testing::ExpectPng;
using ::railid::testing::HaveMatplotlib;
using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunResult;
using ::railid::testing::TempDir;

std::string Study() {
  return R"({"format": "railid-study/1", "params": ")" RAILID_SOURCE_DIR
         R"(/datasets/params/manchester_ballasted.json",
  "variables": {"secondary_k": {"set": ["k5", "k6"], "bounds": [5e4, 1.5e6],
                                "scale": "log"},
                "secondary_s": {"set": ["s5", "s6"], "bounds": [1.5e6, 4e6]}},
  "objective": {"maximize": "min_damping_ratio", "band_hz": [0, 3]},
  "constraints": [{"quantity": "carbody_bounce_hz", "band_hz": [0, 3],
                   "min": 1.45}],
  "speeds": [50],
  "algorithm": {"name": "GN_ISRES", "max_evaluations": 40}})";
}

TEST(PlotStudy, SweepAndTuneDrawTheirFigures) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  const TempDir dir;
  const std::string study = dir.File("study.json", Study());
  RunResult r = RunIdentify({"sweep",
                             study,
                             "--grid",
                             "secondary_k=4",
                             "secondary_s=3",
                             "--plot",
                             dir.Path("sweep"),
                             "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectPng(dir.Path("sweep/sweep_objective_0_min_damping_ratio.png"));
  ExpectPng(dir.Path("sweep/sweep_constraint_1_carbody_bounce_hz.png"));
  r = RunIdentify({"sweep",
                   study,
                   "--grid",
                   "secondary_k=4",
                   "--plot",
                   dir.Path("line"),
                   "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectPng(dir.Path("line/sweep_objective_0_min_damping_ratio.png"));
  r = RunIdentify({"tune", study, "--plot", dir.Path("tune"), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectPng(dir.Path("tune/convergence.png"));
  ExpectPng(dir.Path("tune/variables.png"));
}

TEST(PlotStudy, OtherFormatIsBadInputAndWritesNothing) {
  const TempDir dir;
  const std::string bad = dir.File("bad.json", R"({"format": "railid-fit/1"})");
  const std::string command =
      "/usr/bin/python3 " RAILID_SOURCE_DIR "/tools/plot_study.py '" + bad +
      "' --out '" + dir.Path("out") + "' 2>/dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(std::filesystem::exists(dir.Path("out")));
}

}  // namespace plot_study_test
}  // namespace railid
