// SPDX-License-Identifier: MIT
// Contact validity: the smallest contact force of a synthesised record
// against the closed form of a harmonic (static load minus |a H_i|, from
// ComputeFrequencyResponse and SolveStaticDirect, no FFT), the generator's
// mark, the command's warning and --strict, and the fit's note.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <filesystem>

#include "railid/coupled/static_solution.h"
#include "railid/identification/fit.h"
#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"
#include "railid/response/frf.h"
#include "railid/workflows/simulate.h"
#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace simulate_contact_test {

using ::testing::HasSubstr;

constexpr char kManchester[] =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";
constexpr double kWavelength = 1.0;  // 50 Hz at 50 m/s, in the P2 band

IrregularitySpec Harmonic(double amplitude) {
  return {{HarmonicComponent{amplitude, kWavelength, 0.0}}, 1};
}

// F_i,static - a |H_i| of each wheel [N], and a |H_i|.
struct Troughs {
  std::array<double, 4> force;
  std::array<double, 4> amplitude;
};

Troughs ClosedFormTroughs(const Parameters<double>& p, double amplitude) {
  const FrequencyResponse h =
      ComputeFrequencyResponse(BuildCoupledModel(p), p.v / kWavelength);
  const StaticSolution<double> statics = SolveStaticDirect(p);
  Troughs out;
  for (int i = 0; i < 4; ++i) {
    out.amplitude[i] = amplitude * std::abs(h.contact_force[i]);
    out.force[i] = statics.contact_force[i] - out.amplitude[i];
  }
  return out;
}

SimulateOptions Options() {
  SimulateOptions o;
  o.duration = 1.0;
  o.force_resolution = 0.0;
  o.profile_resolution = 0.0;
  return o;
}

TEST(SimulateContact, SmallestForceIsTheClosedFormAndTensileIsMarked) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  for (const double amplitude : {2e-5, 4e-4}) {
    const SimulationResult r =
        Simulate(p, kManchester, Harmonic(amplitude), "", Options());
    const Troughs c = ClosedFormTroughs(p, amplitude);
    const double smallest = *std::min_element(c.force.begin(), c.force.end());
    const double largest =
        *std::max_element(c.amplitude.begin(), c.amplitude.end());
    // 50 Hz sampled at 2048 Hz: a trough is missed by at most
    // 1 - cos(pi 50 / 2048) = 2.9e-3 of the amplitude. The wheel is one
    // whose trough is the smallest within that (wheels 2 and 4 nearly tie).
    const double tolerance = 3e-3 * largest;
    EXPECT_NEAR(r.min_contact.force, smallest, tolerance) << amplitude;
    EXPECT_NEAR(c.force[r.min_contact.wheel - 1], smallest, 2 * tolerance)
        << amplitude;
    EXPECT_EQ(r.dataset.generator->tensile_contact.has_value(), smallest < 0.0)
        << amplitude;
  }
  const SimulationResult tensile =
      Simulate(p, kManchester, Harmonic(4e-4), "", Options());
  ASSERT_LT(tensile.min_contact.force, 0.0);
  const ContactMinimum& mark = *tensile.dataset.generator->tensile_contact;
  EXPECT_EQ(mark.force, tensile.min_contact.force);
  const auto n = static_cast<std::size_t>(std::llround(mark.t * 2048.0));
  EXPECT_EQ(tensile.dataset.record.contact_force[mark.wheel - 1][n],
            mark.force);
  // The mark goes through the file.
  const Dataset back = DatasetFromJson(DatasetToJson(tensile.dataset), "m");
  ASSERT_TRUE(back.generator->tensile_contact.has_value());
  EXPECT_EQ(back.generator->tensile_contact->wheel, mark.wheel);
  EXPECT_EQ(back.generator->tensile_contact->t, mark.t);
}

TEST(SimulateContact, FitSaysWhenItsModelRecordIsTensile) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  Dataset d = Simulate(p, kManchester, Harmonic(4e-4), "", Options()).dataset;
  FitOptions o;
  o.method = FitMethod::kLocal;
  o.free = {"s"};
  const FitSummary r = Fit(d, o);
  EXPECT_LT(r.quality.min_contact.force, 0.0);
  bool said = false;
  for (const std::string& note : r.notes)
    said = said || note.find("tensile") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(SimulateCommand, WarnsOfATensileRecordAndStrictRefusesIt) {
  const testing::TempDir dir("railid_contact");
  dir.File("h.json",
           R"({"components": [{"harmonic": {"amplitude_m": 0.0004, )"
           R"("wavelength_m": 1}}]})");
  const std::vector<std::string> base = {"simulate",
                                         "--params",
                                         kManchester,
                                         "--irregularity",
                                         dir.Path("h.json"),
                                         "--duration",
                                         "1",
                                         "-q",
                                         "--out"};
  std::vector<std::string> args = base;
  args.push_back(dir.Path("d.json"));
  const testing::RunResult warned = testing::RunIdentify(args);
  ASSERT_EQ(warned.exit_code, 0) << warned.err;
  // Even with -q: the record is outside the model's validity.
  EXPECT_THAT(warned.err,
              HasSubstr("identify simulate: warning: the record "
                        "is tensile: wheel "));
  EXPECT_THAT(warned.err, HasSubstr(" kN at t = "));
  args = base;
  args.push_back(dir.Path("strict.json"));
  args.push_back("--strict");
  const testing::RunResult strict = testing::RunIdentify(args);
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_THAT(strict.err,
              HasSubstr("identify: error: --strict: the record "
                        "is tensile"));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("strict.json")));
}

}  // namespace simulate_contact_test
}  // namespace railid
