// SPDX-License-Identifier: MIT
// `identify simulate --engine fe`: the same railid-dataset/1 record as the
// exact engine (it loads, same length and geometry, forces close to the
// exact engine's on continuous support), the support and contact options,
// and their errors (exit code 2, no output).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"
#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace fe_simulate_test {

using ::testing::HasSubstr;

constexpr const char* kManchester =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";
constexpr const char* kHarmonic =
    R"({"components": [{"harmonic": {"amplitude_m": 2e-4, "wavelength_m": 1.3}}]})";

TEST(SimulateFeEngine, LibraryCallWritesTheSameRecordAsTheExactEngine) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  IrregularitySpec spec;
  HarmonicComponent h;
  h.amplitude = 2e-4;
  h.wavelength = 1.3;
  spec.components.push_back(h);
  SimulateOptions o;
  o.duration = 0.25;
  o.sample_rate = 1024.0;
  o.x0 = 500.0;
  o.profile_resolution = 0.0;
  o.force_resolution = 0.0;
  const SimulationResult exact = Simulate(p, kManchester, spec, "", o);
  o.engine = SimulationEngine::kFe;
  const SimulationResult fe = Simulate(p, kManchester, spec, "", o);
  ASSERT_TRUE(fe.fe.has_value());
  EXPECT_LT(fe.lead_in.seconds, exact.lead_in.seconds);
  const ForceRecord& a = exact.dataset.record;
  const ForceRecord& b = fe.dataset.record;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.x0, b.x0);
  EXPECT_EQ(a.sample_rate, b.sample_rate);
  double worst = 0.0;
  for (int i = 0; i < 4; ++i)
    for (std::size_t n = 0; n < a.size(); ++n)
      worst = std::max(worst,
                       std::abs(a.contact_force[i][n] - b.contact_force[i][n]));
  EXPECT_LT(worst, 0.01 * exact.dynamic_rms * std::sqrt(2.0));
  // The FE engine's options are refused with the exact engine.
  o.engine = SimulationEngine::kExact;
  o.fe_contact = FeContactLaw::kHertz;
  EXPECT_EQ(testing::CatchInputError([&] {
              Simulate(p, kManchester, spec, "", o);
            }).where(),
            "fe_contact");
}

TEST(SimulateFeEngine, CommandWritesADatasetWithDiscreteSupportAndHertz) {
  const testing::TempDir dir("railid_fe_simulate");
  dir.File("h.json", kHarmonic);
  const std::string support =
      dir.File("s.json",
               R"({"format": "railid-fe-support/1", "type": "discrete",
          "segments": [{"x_start": 0, "x_end": 1e4, "ballast_stiffness": 2e8}]})");
  const std::string out = dir.Path("d.json");
  const testing::RunResult r = testing::RunIdentify({"simulate",
                                                     "--params",
                                                     kManchester,
                                                     "--irregularity",
                                                     dir.Path("h.json"),
                                                     "--duration",
                                                     "0.1",
                                                     "--rate",
                                                     "1024",
                                                     "--engine",
                                                     "fe",
                                                     "--support",
                                                     "discrete",
                                                     "--support-file",
                                                     support,
                                                     "--contact",
                                                     "hertz",
                                                     "--out",
                                                     out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("finite elements: discrete support, hertz"));
  const Dataset d = LoadDatasetFile(out);
  EXPECT_EQ(d.record.size(), 102u);
  EXPECT_THAT(d.description, HasSubstr("fe engine, discrete support"));
  for (const auto& channel : d.record.contact_force)
    for (double f : channel) EXPECT_GT(f, 0.0);
}

TEST(SimulateFeEngine, BadEngineOptionsExitTwoWithoutOutput) {
  const testing::TempDir dir("railid_fe_simulate");
  dir.File("h.json", kHarmonic);
  const std::string continuous = dir.File(
      "c.json", R"({"format": "railid-fe-support/1", "type": "continuous"})");
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--engine", "fem"},
           {"--support", "discrete"},
           {"--engine", "fe", "--support", "sleepers"},
           {"--engine", "fe", "--contact", "rigid"},
           {"--engine",
            "fe",
            "--support",
            "discrete",
            "--support-file",
            continuous},
           {"--engine", "fe", "--support-file", dir.Path("missing.json")}}) {
    std::vector<std::string> command = {"simulate",
                                        "--params",
                                        kManchester,
                                        "--irregularity",
                                        dir.Path("h.json"),
                                        "--duration",
                                        "0.1",
                                        "--out",
                                        dir.Path("d.json")};
    command.insert(command.end(), args.begin(), args.end());
    const testing::RunResult r = testing::RunIdentify(command);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.Path("d.json")));
  }
}

}  // namespace fe_simulate_test
}  // namespace railid
