// SPDX-License-Identifier: MIT
// tools/plot_roots.py, tools/plot_frf.py and tools/plot_fe_vs_exact.py draw
// their figures from what the real binary writes (identify stability, frf,
// simulate with both engines), and refuse a file of another format with
// exit code 2 and nothing written. Skipped when /usr/bin/python3 has no
// matplotlib.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "testing/cli_runner.h"
#include "testing/script_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace plot_tools_test {

using ::railid::testing::ExpectPng;
using ::railid::testing::HaveMatplotlib;
using ::railid::testing::ReadFile;
using ::railid::testing::RunIdentify;
using ::railid::testing::RunPythonScript;
using ::railid::testing::RunResult;
using ::railid::testing::ScriptRun;
using ::railid::testing::TempDir;

const std::string kSourceDir = RAILID_SOURCE_DIR;
const std::string kManchester =
    kSourceDir + "/datasets/params/manchester_ballasted.json";
std::string Tool(const std::string& name) {
  return kSourceDir + "/tools/" + name;
}

TEST(PlotRoots, DrawsTheRootLocusWithItsCriticalSpeed) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  const TempDir dir;
  const RunResult r = RunIdentify({"stability",
                                   "-q",
                                   "--params",
                                   kManchester,
                                   "--fmax",
                                   "60",
                                   "--vmin",
                                   "10",
                                   "--vmax",
                                   "90",
                                   "--steps",
                                   "5",
                                   "--out",
                                   dir.Path("stability.json")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ScriptRun plot =
      RunPythonScript(Tool("plot_roots.py"),
                      {dir.Path("stability.json"), dir.Path("roots.png")});
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  ExpectPng(dir.Path("roots.png"));
}

TEST(PlotFrf, DrawsTheResponsesAndRefusesAnotherFormat) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  const TempDir dir;
  const RunResult r = RunIdentify({"frf",
                                   "-q",
                                   "--params",
                                   kManchester,
                                   "--fmin",
                                   "0.5",
                                   "--fmax",
                                   "100",
                                   "--n",
                                   "200",
                                   "--out",
                                   dir.Path("frf.json")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ScriptRun plot =
      RunPythonScript(Tool("plot_frf.py"),
                      {dir.Path("frf.json"), "--out", dir.Path("frf.png")});
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  ExpectPng(dir.Path("frf.png"));
  plot = RunPythonScript(Tool("plot_frf.py"),
                         {kManchester, "--out", dir.Path("bad.png")});
  EXPECT_EQ(plot.exit_code, 2);
  EXPECT_NE(plot.err.find("railid-frf/1"), std::string::npos) << plot.err;
  EXPECT_FALSE(std::filesystem::exists(dir.Path("bad.png")));
}

TEST(PlotFeVsExact, DrawsOverlayDifferenceAndSpectra) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  const TempDir dir;
  for (const char* engine : {"exact", "fe"}) {
    const RunResult r = RunIdentify(
        {"simulate",
         "-q",
         "--params",
         kManchester,
         "--irregularity",
         kSourceDir + "/datasets/irregularity/german_low_rough.json",
         "--engine",
         engine,
         "--duration",
         "0.5",
         "--rate",
         "512",
         "--x0",
         "400",
         "--out",
         dir.Path(std::string(engine) + ".json")});
    ASSERT_EQ(r.exit_code, 0) << engine << ": " << r.err;
  }
  const ScriptRun plot = RunPythonScript(Tool("plot_fe_vs_exact.py"),
                                         {dir.Path("exact.json"),
                                          dir.Path("fe.json"),
                                          "--out",
                                          dir.Path("fe.png")});
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  ExpectPng(dir.Path("fe.png"));
}

}  // namespace plot_tools_test
}  // namespace railid
