// SPDX-License-Identifier: MIT
// identify simulate as a library call and as a command: datasets that load,
// truth and fit blocks, seeded noise of the requested level, error messages
// naming the shortfall, and the bundled datasets reproducing byte for byte.
#include "railid/workflows/simulate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include "railid/core/format.h"
#include "railid/coupled/static_solution.h"
#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"
#include "railid/response/frf.h"
#include "testing/cli_runner.h"
#include "testing/test_util.h"

namespace railid {
namespace simulate_test {

using testing::CatchInputError;
using ::testing::HasSubstr;

constexpr const char* kManchester =
    RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json";

constexpr const char* kHarmonicSpec =
    R"({"components": [{"harmonic": {"amplitude_m": 0.001, "wavelength_m": 2.5}}]})";

IrregularitySpec Harmonic(double amplitude, double wavelength) {
  IrregularitySpec spec;
  HarmonicComponent h;
  h.amplitude = amplitude;
  h.wavelength = wavelength;
  spec.components.push_back(h);
  return spec;
}

// Largest deviation of the record from static + exact harmonic steady state.
double HarmonicRecordError(const Parameters<double>& p,
                           double amplitude,
                           double wavelength,
                           double dx,
                           SimulationResult* result) {
  SimulateOptions o;
  o.duration = 2.0;
  o.profile_dx = dx;
  o.profile_resolution = 0.0;
  o.force_resolution = 0.0;
  *result = Simulate(p, kManchester, Harmonic(amplitude, wavelength), "", o);
  const double f = p.v / wavelength;
  const double kappa = 2 * M_PI / wavelength;
  const FrequencyResponse exact =
      ComputeFrequencyResponse(BuildCoupledModel(p), f);
  const StaticSolution<double> statics = SolveStaticDirect(p);
  const ForceRecord& rec = result->dataset.record;
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> a =
        amplitude * std::exp(std::complex<double>(0, kappa * rec.x0)) *
        exact.contact_force[i];
    for (std::size_t n = 0; n < rec.size(); ++n) {
      const double t = n / rec.sample_rate;
      const double expected =
          statics.contact_force[i] +
          (a * std::exp(std::complex<double>(0, 2 * M_PI * f * t))).real();
      worst = std::max(worst, std::abs(rec.contact_force[i][n] - expected));
    }
  }
  return worst;
}

TEST(Simulate, HarmonicSpecGivesTheFrfThroughTheSampledProfile) {
  // Through the whole path (spec -> profile on a grid -> linear
  // interpolation -> record). The interpolation error of the profile,
  // at most e = a (kappa dx)^2 / 8, reaches the force through at most the
  // four contact springs: |error| <= 4 sH e (it is aliased from above the
  // internal Nyquist frequency, so it does not fall off smoothly with dx).
  const Parameters<double> p = LoadParametersFile(kManchester);
  const double amplitude = 1e-3, wavelength = 4.0;
  const double kappa = 2 * M_PI / wavelength;
  SimulationResult fine;
  for (double dx : {0.005, 0.0025, 0.000625}) {
    const double bound =
        4 * p.contact.sH * amplitude * std::pow(kappa * dx, 2) / 8;
    EXPECT_LT(HarmonicRecordError(p, amplitude, wavelength, dx, &fine), bound)
        << "dx = " << dx << " m";
  }
  // Truth defaults to s, k, sH, kH; no fit block unless asked.
  ASSERT_EQ(fine.dataset.truth.size(), 4u);
  EXPECT_EQ(fine.dataset.truth[0].first, "s");
  EXPECT_EQ(fine.dataset.truth[0].second, p.track.s);
  EXPECT_FALSE(fine.dataset.fit.has_value());
  // The dataset's own coverage rule accepts what was written.
  RequireIrregularityCoverage(fine.dataset, fine.lead_in.seconds, "the test");
}

TEST(Simulate, RelativeNoiseHasTheRequestedLevelAndIsSeeded) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  IrregularitySpec spec;
  SpectrumComponent c;
  c.spectrum = IrregularitySpectrum::kGermanLow;
  spec.components.push_back(c);
  SimulateOptions o;
  o.duration = 4.0;
  o.force_resolution = 0.0;
  const SimulationResult clean = Simulate(p, kManchester, spec, "", o);
  o.noise_relative = 0.05;
  o.noise_seed = 9;
  const SimulationResult noisy = Simulate(p, kManchester, spec, "", o);
  const SimulationResult again = Simulate(p, kManchester, spec, "", o);
  EXPECT_EQ(noisy.dataset.record.contact_force,
            again.dataset.record.contact_force);
  std::array<std::vector<double>, 4> difference;
  for (int i = 0; i < 4; ++i) {
    for (std::size_t n = 0; n < clean.dataset.record.size(); ++n) {
      difference[i].push_back(noisy.dataset.record.contact_force[i][n] -
                              clean.dataset.record.contact_force[i][n]);
    }
  }
  EXPECT_NEAR(
      noisy.noise_sigma, 0.05 * clean.dynamic_rms, 1e-9 * clean.dynamic_rms);
  // 32768 samples: the rms of the noise is within 2 % of sigma (5 sigma).
  EXPECT_NEAR(
      RecordRms(difference), noisy.noise_sigma, 0.02 * noisy.noise_sigma);
}

TEST(Simulate, ProfileShortfallIsNamedInMetres) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  SampledProfile profile;
  profile.x_start = 0.0;
  profile.dx = 0.01;
  profile.values.assign(20001, 0.0);  // 200 m: far too short for 20 s lead-in
  SimulateOptions o;
  o.duration = 1.0;
  o.x0 = 150.0;
  o.before = BeforeProfile::kRefuse;
  const InputError e = CatchInputError(
      [&] { Simulate(p, kManchester, profile, "prof.json", o); });
  EXPECT_EQ(e.file(), "prof.json");
  EXPECT_EQ(e.where(), "/values");
  EXPECT_THAT(e.detail(), HasSubstr("missing at the start"));
  EXPECT_THAT(e.detail(), HasSubstr(" m"));
  // The end is the leading wheel at the last sample (n = 2048 at 2048 Hz),
  // x0 + v 2047 / 2048 s + L_1; the lead-out past it is not asked for.
  const double end = 150.0 + p.v * 2047.0 / 2048.0 + Derive(p).L[0];
  EXPECT_THAT(e.detail(),
              HasSubstr(FormatMetres(end - 200.0) + " missing at the end"));
  profile.values.resize(static_cast<std::size_t>(std::ceil(end / 0.01)) + 1);
  o.before = BeforeProfile::kZero;
  EXPECT_NO_THROW(Simulate(p, kManchester, profile, "prof.json", o));
}

// --before zero: a zero-filled lead-in gives the record of the profile with
// its zeros written out (a second synthesis path: the profile given whole),
// and the dataset stores that profile and says how much was filled.
TEST(Simulate, ZeroBeforeTheProfileIsTheRecordOfTheZeroPaddedProfile) {
  const Parameters<double> p = LoadParametersFile(kManchester);
  const LeadIn lead = RequiredLeadIn(p, 1e-8);
  SimulateOptions o;
  o.duration = 0.5;
  o.x0 = 100.0;
  o.force_resolution = 0.0;
  SampledProfile profile;
  profile.dx = 0.05;
  profile.x_start = 50.0;
  for (int j = 0; j < 2000; ++j)
    profile.values.push_back(1e-3 * std::sin(0.7 * j * profile.dx));
  const SimulationResult zero = Simulate(p, kManchester, profile, "", o);
  const double filled =
      profile.x_start - (100.0 + Derive(p).L[3] - p.v * lead.seconds);
  EXPECT_NEAR(zero.zero_filled_m, filled, profile.dx);
  ASSERT_TRUE(zero.dataset.generator->zero_filled_m.has_value());
  EXPECT_EQ(*zero.dataset.generator->zero_filled_m, zero.zero_filled_m);
  ASSERT_FALSE(zero.notes.empty());
  EXPECT_THAT(zero.notes.back(), HasSubstr("zero-filled"));
  SampledProfile padded = profile;
  const auto m = static_cast<std::size_t>(
      std::llround(zero.zero_filled_m / profile.dx));
  padded.values.insert(padded.values.begin(), m, 0.0);
  padded.x_start -= static_cast<double>(m) * profile.dx;
  EXPECT_EQ(zero.dataset.irregularity->values, padded.values);
  const SimulationResult given = Simulate(p, kManchester, padded, "", o);
  EXPECT_EQ(given.dataset.record.contact_force,
            zero.dataset.record.contact_force);
  EXPECT_FALSE(given.dataset.generator->zero_filled_m.has_value());
}

TEST(Simulate, RejectsStandingAndUnstableVehiclesAndBadOptions) {
  Parameters<double> p = LoadParametersFile(kManchester);
  const IrregularitySpec spec = Harmonic(1e-3, 3.0);
  p.v = 0.0;
  EXPECT_EQ(
      CatchInputError([&] { Simulate(p, "P.json", spec, "", {}); }).where(),
      "/v");
  p.v = 950.0;  // above the critical speed 880 m/s (docs/spectrum.md)
  const InputError unstable =
      CatchInputError([&] { Simulate(p, "P.json", spec, "", {}); });
  EXPECT_EQ(unstable.where(), "/v");
  EXPECT_THAT(unstable.detail(), HasSubstr("unstable"));
  p.v = 50.0;
  SimulateOptions o;
  o.duration = -1.0;
  EXPECT_EQ(
      CatchInputError([&] { Simulate(p, "P.json", spec, "", o); }).where(),
      "duration");
  o = {};
  o.noise_sigma = 10.0;
  o.noise_relative = 0.02;
  EXPECT_EQ(
      CatchInputError([&] { Simulate(p, "P.json", spec, "", o); }).where(),
      "noise_relative");
  o = {};
  o.free = {"sh"};
  EXPECT_EQ(
      CatchInputError([&] { Simulate(p, "P.json", spec, "", o); }).where(),
      "free");
}

TEST(SimulateOptions, ValidateNamesTheField) {
  EXPECT_NO_THROW(SimulateOptions().Validate());
  const auto where = [](const std::function<void(SimulateOptions*)>& change) {
    SimulateOptions o;
    change(&o);
    return CatchInputError([&] { o.Validate(); }).where();
  };
  EXPECT_EQ(where([](SimulateOptions* o) { o->sample_rate = 0.0; }),
            "sample_rate");
  EXPECT_EQ(where([](SimulateOptions* o) { o->noise_sigma = -1.0; }),
            "noise_sigma");
  EXPECT_EQ(where([](SimulateOptions* o) { o->oversampling = 0; }),
            "oversampling");
  EXPECT_EQ(where([](SimulateOptions* o) { o->x0 = NAN; }), "x0");
  EXPECT_EQ(where([](SimulateOptions* o) { o->profile_dx = 0.0; }),
            "profile_dx");
  EXPECT_EQ(where([](SimulateOptions* o) { o->truth = {"sh"}; }), "truth");
  EXPECT_EQ(where([](SimulateOptions* o) {
              o->band_hz = std::array<double, 2>{5.0, 2.0};
            }),
            "band_hz");
  EXPECT_EQ(where([](SimulateOptions* o) { o->fe_support = FeSupport(); }),
            "fe_support");
}

TEST(SimulateCommand, OptionErrorsNameTheFlag) {
  const testing::TempDir dir("railid_simulate");
  dir.File("h.json", kHarmonicSpec);
  const testing::RunResult r = testing::RunIdentify({"simulate",
                                                     "--params",
                                                     kManchester,
                                                     "--irregularity",
                                                     dir.Path("h.json"),
                                                     "--dx",
                                                     "-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("identify: error: --dx: expected a grid spacing > 0 m"));
}

TEST(SimulateCommand, WritesADatasetThatLoads) {
  const testing::TempDir dir("railid_simulate");
  dir.File("h.json", kHarmonicSpec);
  const std::string out = dir.Path("d.json");
  const testing::RunResult r = testing::RunIdentify({"simulate",
                                                     "--params",
                                                     kManchester,
                                                     "--irregularity",
                                                     dir.Path("h.json"),
                                                     "--duration",
                                                     "1",
                                                     "--noise",
                                                     "1%",
                                                     "--free",
                                                     "s,sH",
                                                     "--band",
                                                     "2,500",
                                                     "--out",
                                                     out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("lead-in"));
  const Dataset d = LoadDatasetFile(out);
  EXPECT_EQ(d.record.size(), 2048u);
  ASSERT_TRUE(d.fit.has_value());
  EXPECT_EQ(d.fit->free, (std::vector<std::string>{"s", "sH"}));
  ASSERT_TRUE(d.irregularity.has_value());
}

TEST(SimulateCommand, BeforeChoosesBetweenZerosAndRefusal) {
  // A 1100 m profile from x = 0 and x0 = 1000 m: the trailing wheel starts
  // at 989.22 m, and the 20.37 s lead-in at 50 m/s wants 29.3 m more behind
  // the profile, 30 points of its 1 m grid.
  const testing::TempDir dir("railid_simulate");
  std::string values;
  for (int j = 0; j <= 1100; ++j)
    values += (j ? "," : "") + std::to_string(1e-4 * std::sin(0.9 * j));
  dir.File("p.json", R"({"x_start": 0, "dx": 1, "values": [)" + values + "]}");
  const auto run = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"simulate",
                                     "--params",
                                     kManchester,
                                     "--irregularity",
                                     dir.Path("p.json"),
                                     "--duration",
                                     "0.5",
                                     "--x0",
                                     "1000",
                                     "--out",
                                     dir.Path("d.json")};
    args.insert(args.end(), extra.begin(), extra.end());
    return testing::RunIdentify(args);
  };
  const testing::RunResult zero = run({});
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  EXPECT_THAT(zero.err, HasSubstr("m zero-filled"));
  const Dataset d = LoadDatasetFile(dir.Path("d.json"));
  ASSERT_TRUE(d.generator->zero_filled_m.has_value());
  EXPECT_EQ(*d.generator->zero_filled_m, 30.0);
  EXPECT_EQ(d.irregularity->x_start, -30.0);
  std::filesystem::remove(dir.Path("d.json"));
  const testing::RunResult refuse = run({"--before", "refuse"});
  EXPECT_EQ(refuse.exit_code, 2);
  EXPECT_THAT(refuse.err, HasSubstr("m missing at the start"));
  const testing::RunResult bad = run({"--before", "smooth"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--before: \"smooth\": expected \"zero\""));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("d.json")));
}

TEST(SimulateCommand, BadNoiseAndEngineExitTwoWithoutOutput) {
  const testing::TempDir dir("railid_simulate");
  dir.File("h.json", kHarmonicSpec);
  for (const auto& [option, value, expected] :
       std::vector<std::array<std::string, 3>>{
           {"--noise", "2 %", "--noise"},
           {"--noise", "-3", "--noise"},
           {"--engine", "fem", "--engine"},
           {"--rate", "0", "--rate"},
           {"--v", "-5", "--v"}}) {
    const std::string out = dir.Path("d.json");
    const testing::RunResult r = testing::RunIdentify({"simulate",
                                                       "--params",
                                                       kManchester,
                                                       "--irregularity",
                                                       dir.Path("h.json"),
                                                       option,
                                                       value,
                                                       "--out",
                                                       out});
    EXPECT_EQ(r.exit_code, 2) << option << " " << value << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(expected));
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(BundledDatasets, ReproduceByteForByte) {
  // tools/make_datasets --check regenerates every dataset with this build's
  // identify and compares the bytes.
  const std::string command = std::string("RAILID_IDENTIFY=") +
                              RAILID_IDENTIFY_PATH + " " + RAILID_SOURCE_DIR +
                              "/tools/make_datasets --check 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0);
}

TEST(BundledDatasets, LoadWithTheirTruthAndFitBlocks) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           RAILID_SOURCE_DIR "/datasets/synthetic")) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    const Dataset d = LoadDatasetFile(entry.path().string());
    EXPECT_LE(std::filesystem::file_size(entry.path()), 4u << 20);
    EXPECT_GE(d.record.sample_rate, 2048.0);
    ASSERT_TRUE(d.fit.has_value());
    ASSERT_TRUE(d.irregularity.has_value());
    const LeadIn lead = RequiredLeadIn(d.params, 1e-8);
    RequireIrregularityCoverage(d, lead.seconds, "the test");
    for (const auto& [name, value] : d.truth) {
      Parameters<double> copy = d.params;
      EXPECT_EQ(ParameterByIndex(copy, ParameterIndex(name)), value) << name;
    }
  }
  EXPECT_GE(count, 6);
}

// The linear contact is valid only where the wheel presses on the rail.
// Every bundled record is compressive by more than 5 noise sigmas unless its
// generator block marks it tensile, and a mark agrees with the stored
// samples to 5 sigmas (the marker is of the noise-free record).
TEST(BundledDatasets, CompressiveUnlessMarkedTensile) {
  int tensile = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           RAILID_SOURCE_DIR "/datasets/synthetic")) {
    if (entry.path().extension() != ".json") continue;
    const Dataset d = LoadDatasetFile(entry.path().string());
    ASSERT_TRUE(d.generator.has_value()) << entry.path();
    const double sigma = d.generator->noise_sigma;
    double smallest = 1e300;
    for (const auto& channel : d.record.contact_force)
      for (double f : channel) smallest = std::min(smallest, f);
    const auto& mark = d.generator->tensile_contact;
    if (!mark) {
      EXPECT_GT(smallest, 5.0 * sigma) << entry.path();
      continue;
    }
    ++tensile;
    EXPECT_LT(smallest, 0.0) << entry.path();
    const auto n = static_cast<std::size_t>(
        std::llround(mark->t * d.record.sample_rate));
    EXPECT_NEAR(d.record.contact_force[mark->wheel - 1][n],
                mark->force,
                5.0 * sigma + 1e-3)
        << entry.path();
    EXPECT_NEAR(smallest, mark->force, 5.0 * sigma + 1e-3) << entry.path();
  }
  // The two German-high ballasted records (docs/dataset-format.md).
  EXPECT_EQ(tensile, 2);
}

}  // namespace simulate_test
}  // namespace railid
