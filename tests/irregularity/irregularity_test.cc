// SPDX-License-Identifier: MIT
// SampleIrregularity (irregularity.h): every deterministic component against
// its formula typed in here (harmonic, cosine dip, dipped joints, linear
// interpolation of a measured profile), random components against
// GenerateProfileAt with the documented seed rule and band clipping, the sum
// of components, window independence of the random field (phases anchored at
// x = 0) and the input errors.
#include "railid/irregularity/irregularity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "railid/core/error.h"
#include "railid/irregularity/spectra.h"
#include "testing/test_util.h"

namespace railid {
namespace irregularity_test {

using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;
// Deterministic components against the formula evaluated here (absolute, in
// units of the component's amplitude or depth): rounding of x and cos only.
constexpr double kFormulaTolerance = 1e-14;
// Random field on two overlapping windows (absolute) [m].
constexpr double kWindowTolerance = 1e-12;
// Sums of components against the sum of the parts (absolute, relative to
// the largest part): different addition order only.
constexpr double kSumTolerance = 1e-14;

double Position(const SampledProfile& p, std::size_t j) {
  return p.x_start + p.dx * static_cast<double>(j);
}

// The cosine dip of irregularity.h, typed in from its definition.
double ReferenceDip(double x, double center, double depth, double length) {
  const double d = x - center;
  if (std::abs(d) >= length / 2.0) return 0.0;
  return depth * (1.0 + std::cos(2.0 * kPi * d / length)) / 2.0;
}

IrregularitySpec Spec(std::vector<IrregularityComponent> components,
                      uint64_t seed = 1) {
  IrregularitySpec spec;
  spec.components = std::move(components);
  spec.seed = seed;
  return spec;
}

SpectrumComponent Spectrum(IrregularitySpectrum s,
                           double lmin,
                           double lmax,
                           int harmonics = 200) {
  SpectrumComponent c;
  c.spectrum = s;
  c.wavelength_min = lmin;
  c.wavelength_max = lmax;
  c.harmonics = harmonics;
  return c;
}

// ----------------------------------------------------------------------------
// Deterministic components.

TEST(SampleIrregularity, HarmonicIsExact) {
  HarmonicComponent h;
  h.amplitude = 1.5e-3;
  h.wavelength = 2.0;
  h.phase = 0.3;
  const SampledProfile p = SampleIrregularity(Spec({h}), -1.25, 0.05, 200);
  ASSERT_EQ(p.values.size(), 200u);
  EXPECT_EQ(p.x_start, -1.25);
  EXPECT_EQ(p.dx, 0.05);
  for (std::size_t j = 0; j < p.values.size(); ++j) {
    const double x = Position(p, j);
    EXPECT_NEAR(p.values[j],
                1.5e-3 * std::cos(2.0 * kPi * x / 2.0 + 0.3),
                kFormulaTolerance * h.amplitude)
        << "x = " << x;
  }
  // Phase 0, wavelength 2 m on a grid through 0, 0.5, 1, 1.5: A, 0, -A, 0.
  h.phase = 0.0;
  const SampledProfile q = SampleIrregularity(Spec({h}), 0.0, 0.5, 4);
  EXPECT_NEAR(q.values[0], 1.5e-3, kFormulaTolerance * h.amplitude);
  EXPECT_NEAR(q.values[1], 0.0, kFormulaTolerance * h.amplitude);
  EXPECT_NEAR(q.values[2], -1.5e-3, kFormulaTolerance * h.amplitude);
  EXPECT_NEAR(q.values[3], 0.0, kFormulaTolerance * h.amplitude);
}

TEST(SampleIrregularity, DipShape) {
  DipComponent d;
  d.x_center = 40.0;
  d.depth = 2e-3;
  d.length = 1.0;
  // dx = 1/8 m: the grid hits the centre, +-length/4 and the ends exactly.
  const SampledProfile p = SampleIrregularity(Spec({d}), 38.0, 0.125, 33);
  auto at = [&](double x) {
    return p.values[static_cast<std::size_t>(std::lround((x - 38.0) / 0.125))];
  };
  EXPECT_NEAR(at(40.0), 2e-3, kFormulaTolerance * d.depth);
  EXPECT_NEAR(at(39.75), 1e-3, kFormulaTolerance * d.depth);
  EXPECT_NEAR(at(40.25), 1e-3, kFormulaTolerance * d.depth);
  for (std::size_t j = 0; j < p.values.size(); ++j) {
    const double x = Position(p, j);
    if (std::abs(x - 40.0) >= 0.5) {
      EXPECT_EQ(p.values[j], 0.0) << "x = " << x;
    } else {
      EXPECT_GT(p.values[j], 0.0) << "x = " << x;
    }
    EXPECT_NEAR(p.values[j],
                ReferenceDip(x, 40.0, 2e-3, 1.0),
                kFormulaTolerance * d.depth);
  }
  // Continuity on a fine grid: no step larger than the maximum slope
  // pi depth / length times dx (the ends included).
  const double fine_dx = 1e-3;
  const SampledProfile f = SampleIrregularity(Spec({d}), 39.0, fine_dx, 2001);
  const double max_step = kPi * d.depth / d.length * fine_dx;
  for (std::size_t j = 1; j < f.values.size(); ++j) {
    EXPECT_LE(std::abs(f.values[j] - f.values[j - 1]), max_step * (1 + 1e-9))
        << "x = " << Position(f, j);
  }
}

TEST(SampleIrregularity, JointsArePeriodicDips) {
  JointsComponent jc;
  jc.x_first = 3.0;
  jc.spacing = 25.0;
  jc.depth = 1e-3;
  jc.length = 0.5;
  const double dx = 1.0 / 32.0;  // 25 m = 800 samples
  const std::size_t period = 800;
  const SampledProfile p = SampleIrregularity(Spec({jc}), -60.0, dx, 3841);
  for (std::size_t j = 0; j < p.values.size(); ++j) {
    const double x = Position(p, j);
    // Independent: the sum over all joints n = -4..4 of the cosine dip.
    double expected = 0.0;
    for (int n = -4; n <= 4; ++n) {
      expected += ReferenceDip(x, 3.0 + 25.0 * n, 1e-3, 0.5);
    }
    EXPECT_NEAR(p.values[j], expected, kFormulaTolerance * jc.depth)
        << "x = " << x;
    if (j + period < p.values.size()) {
      EXPECT_NEAR(p.values[j + period], p.values[j], kFormulaTolerance * 1e-3)
          << "x = " << x;
    }
  }
  // Full depth at the joints -47, -22, 3, 28, 53 m.
  for (double x : {-47.0, -22.0, 3.0, 28.0, 53.0}) {
    const std::size_t j = static_cast<std::size_t>(std::lround((x + 60) / dx));
    EXPECT_NEAR(p.values[j], 1e-3, kFormulaTolerance * jc.depth) << x;
  }
}

// ----------------------------------------------------------------------------
// Random components.

TEST(SampleIrregularity, SpectrumComponentIsGenerateProfileAtWithSeed) {
  SpectrumComponent c =
      Spectrum(IrregularitySpectrum::kGermanHigh, 0.5, 80.0, 300);
  c.scale = 2.5;
  std::vector<std::string> notes;
  const SampledProfile p =
      SampleIrregularity(Spec({c}, 11), -30.0, 0.1, 1500, &notes);
  EXPECT_TRUE(notes.empty());
  const std::vector<double> z =
      GenerateProfileAt(IrregularitySpectrum::kGermanHigh,
                        0.5,
                        80.0,
                        -30.0,
                        0.1,
                        1500,
                        11,
                        300,
                        2.5);
  ASSERT_EQ(p.values.size(), z.size());
  for (std::size_t j = 0; j < z.size(); ++j) EXPECT_EQ(p.values[j], z[j]);
}

TEST(SampleIrregularity, SumOfComponentsWithSeedPerRandomComponent) {
  HarmonicComponent h;
  h.amplitude = 1e-3;
  h.wavelength = 3.0;
  DipComponent d;
  d.x_center = 5.0;
  d.depth = 2e-3;
  d.length = 1.5;
  JointsComponent jc;
  jc.x_first = -2.0;
  jc.spacing = 12.0;
  jc.depth = -5e-4;  // a bump
  jc.length = 0.8;
  const SpectrumComponent a = Spectrum(IrregularitySpectrum::kFra5, 1.524, 50);
  const SpectrumComponent b =
      Spectrum(IrregularitySpectrum::kGermanLow, 0.5, 80.0);
  const double x0 = -10.0, dx = 0.05;
  const std::size_t n = 800;
  const SampledProfile p =
      SampleIrregularity(Spec({a, h, d, b, jc}, 100), x0, dx, n);
  // Random components 0 and 1 use seeds 100 and 101.
  const std::vector<double> za = GenerateProfileAt(
      IrregularitySpectrum::kFra5, 1.524, 50, x0, dx, n, 100, 200, 1.0);
  const std::vector<double> zb = GenerateProfileAt(
      IrregularitySpectrum::kGermanLow, 0.5, 80.0, x0, dx, n, 101, 200, 1.0);
  double largest = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    largest = std::max({largest, std::abs(za[j]), std::abs(zb[j]), 2e-3});
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double x = Position(p, j);
    double expected = za[j] + zb[j] + 1e-3 * std::cos(2.0 * kPi * x / 3.0) +
                      ReferenceDip(x, 5.0, 2e-3, 1.5);
    for (int k = -2; k <= 4; ++k) {
      expected += ReferenceDip(x, -2.0 + 12.0 * k, -5e-4, 0.8);
    }
    EXPECT_NEAR(p.values[j], expected, kSumTolerance * largest) << x;
  }
}

TEST(SampleIrregularity, ClipsBandBelowTwiceTheGridSpacingWithNote) {
  SpectrumComponent c;
  c.spectrum = IrregularitySpectrum::kRailRoughness;
  DefaultWavelengthBand(c.spectrum, &c.wavelength_min, &c.wavelength_max);
  c.harmonics = 400;
  std::vector<std::string> notes;
  const SampledProfile p =
      SampleIrregularity(Spec({c}, 9), 0.0, 0.01, 3000, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0],
            "rail_roughness: wavelengths 0.003-0.02 m are shorter than twice "
            "the grid spacing 0.01 m and are left out");
  const std::vector<double> z =
      GenerateProfileAt(IrregularitySpectrum::kRailRoughness,
                        0.02,
                        0.5,
                        0.0,
                        0.01,
                        3000,
                        9,
                        400,
                        1.0);
  for (std::size_t j = 0; j < z.size(); ++j) EXPECT_EQ(p.values[j], z[j]);
  // notes may be null.
  EXPECT_EQ(SampleIrregularity(Spec({c}, 9), 0.0, 0.01, 3000).values, p.values);
}

TEST(SampleIrregularity, UnsetBandIsTheSpectrumsOwn) {
  // A component built in code without a band gets its spectrum's default
  // band, not the German one (rail roughness: 3 mm - 0.5 m).
  for (const IrregularitySpectrum s : {IrregularitySpectrum::kRailRoughness,
                                       IrregularitySpectrum::kGermanLow,
                                       IrregularitySpectrum::kFra4}) {
    SpectrumComponent unset;
    unset.spectrum = s;
    unset.harmonics = 300;
    SpectrumComponent given = unset;
    DefaultWavelengthBand(s, &given.wavelength_min, &given.wavelength_max);
    EXPECT_EQ(SampleIrregularity(Spec({unset}, 4), 0.0, 0.001, 2000).values,
              SampleIrregularity(Spec({given}, 4), 0.0, 0.001, 2000).values)
        << ToString(s);
  }
}

TEST(SampleIrregularity, DropsWholeBandButKeepsSeedNumbering) {
  SpectrumComponent rough;
  rough.spectrum = IrregularitySpectrum::kRailRoughness;
  DefaultWavelengthBand(
      rough.spectrum, &rough.wavelength_min, &rough.wavelength_max);
  const SpectrumComponent german =
      Spectrum(IrregularitySpectrum::kGermanLow, 0.5, 80.0);
  std::vector<std::string> notes;
  // dx = 0.25 m: 2 dx = 0.5 m, the whole 0.003-0.5 m band is dropped.
  const SampledProfile p =
      SampleIrregularity(Spec({rough, german}, 20), 0.0, 0.25, 400, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_THAT(notes[0], HasSubstr("rail_roughness"));
  EXPECT_THAT(notes[0], HasSubstr("0.003-0.5 m"));
  EXPECT_THAT(notes[0], HasSubstr("left out"));
  // The German component is random component 1: seed 21.
  const std::vector<double> z =
      GenerateProfileAt(IrregularitySpectrum::kGermanLow,
                        0.5,
                        80.0,
                        0.0,
                        0.25,
                        400,
                        21,
                        200,
                        1.0);
  for (std::size_t j = 0; j < z.size(); ++j) EXPECT_EQ(p.values[j], z[j]);
}

TEST(SampleIrregularity, SameSeedSameFieldOnOverlappingWindows) {
  const SpectrumComponent german =
      Spectrum(IrregularitySpectrum::kGermanHigh, 0.5, 80.0, 2000);
  SpectrumComponent rough;
  rough.spectrum = IrregularitySpectrum::kRailRoughness;
  DefaultWavelengthBand(
      rough.spectrum, &rough.wavelength_min, &rough.wavelength_max);
  const IrregularitySpec spec = Spec({german, rough}, 314);
  const double dx = 0.002;
  // Window a: [-10, 30) m; window b starts 7.5 m later (3750 samples) and
  // extends past a, so both start in the middle of each other's blocks.
  const SampledProfile a = SampleIrregularity(spec, -10.0, dx, 20000);
  const SampledProfile b = SampleIrregularity(spec, -2.5, dx, 30000);
  const std::size_t offset = 3750;
  double max_difference = 0.0;
  for (std::size_t j = offset; j < a.values.size(); ++j) {
    max_difference =
        std::max(max_difference, std::abs(a.values[j] - b.values[j - offset]));
  }
  EXPECT_LT(max_difference, kWindowTolerance);
  // Anchored at x = 0: a window starting at 0 is GenerateProfile's grid.
  const SampledProfile c =
      SampleIrregularity(Spec({german}, 314), 0.0, dx, 1000);
  const std::vector<double> z = GenerateProfile(
      IrregularitySpectrum::kGermanHigh, 0.5, 80.0, dx, 1000, 314, 2000);
  for (std::size_t j = 0; j < z.size(); ++j) {
    EXPECT_NEAR(c.values[j], z[j], kWindowTolerance);
  }
}

// ----------------------------------------------------------------------------
// Measured profiles.

ProfileComponent Measured() {
  ProfileComponent c;
  c.file = "measured.csv";
  c.x = {0.0, 1.0, 3.0, 6.0};
  c.r = {0.0, 2e-3, -1e-3, 5e-4};
  return c;
}

TEST(SampleIrregularity, ProfileComponentIsLinearBetweenPoints) {
  const ProfileComponent c = Measured();
  const SampledProfile p = SampleIrregularity(Spec({c}), 0.0, 0.25, 25);
  for (std::size_t j = 0; j < p.values.size(); ++j) {
    const double x = Position(p, j);
    // Independent linear interpolation.
    std::size_t i = 0;
    while (i + 2 < c.x.size() && x > c.x[i + 1]) ++i;
    const double t = (x - c.x[i]) / (c.x[i + 1] - c.x[i]);
    const double expected = c.r[i] + t * (c.r[i + 1] - c.r[i]);
    EXPECT_NEAR(p.values[j], expected, kFormulaTolerance * 2e-3) << x;
  }
  // Exact at the measured points 0, 1, 3, 6 m.
  EXPECT_EQ(p.values[0], 0.0);
  EXPECT_EQ(p.values[4], 2e-3);
  EXPECT_EQ(p.values[12], -1e-3);
  EXPECT_EQ(p.values[24], 5e-4);
  // Halfway between 1 and 3 m.
  EXPECT_NEAR(p.values[8], 0.5e-3, kFormulaTolerance * 2e-3);
}

TEST(SampleIrregularity, ProfileShortfallIsAnInputErrorInMetres) {
  const ProfileComponent c = Measured();
  InputError e = testing::CatchInputError(
      [&] { SampleIrregularity(Spec({c}), 0.0, 0.25, 29); });  // to 7 m
  EXPECT_EQ(e.file(), "measured.csv");
  EXPECT_THAT(e.what(), HasSubstr("1 m short at the end"));
  e = testing::CatchInputError(
      [&] { SampleIrregularity(Spec({c}), -0.5, 0.25, 27); });  // to 6 m
  EXPECT_THAT(e.what(), HasSubstr("0.5 m short at the start"));
  EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("at the end")));
  e = testing::CatchInputError(
      [&] { SampleIrregularity(Spec({c}), -2.0, 0.5, 20); });  // to 7.5 m
  EXPECT_THAT(e.what(), HasSubstr("2 m short at the start"));
  EXPECT_THAT(e.what(), HasSubstr("1.5 m short at the end"));
}

// ----------------------------------------------------------------------------
// Input errors.

TEST(SampleIrregularity, RejectsInvalidGridAndComponents) {
  const IrregularitySpec empty;
  EXPECT_THROW(SampleIrregularity(empty, 0.0, 0.0, 10), InputError);
  EXPECT_THROW(SampleIrregularity(empty, 0.0, -1.0, 10), InputError);
  EXPECT_THROW(SampleIrregularity(empty, std::nan(""), 0.1, 10), InputError);
  EXPECT_EQ(SampleIrregularity(empty, 0.0, 0.1, 3).values,
            std::vector<double>(3, 0.0));

  JointsComponent jc;
  jc.spacing = 1.0;
  jc.length = 1.0;
  InputError e = testing::CatchInputError(
      [&] { SampleIrregularity(Spec({jc}), 0.0, 0.1, 10); });
  EXPECT_EQ(e.where(), "irregularity component 0");
  EXPECT_THAT(e.what(), HasSubstr("spacing"));

  DipComponent d;
  d.length = -1.0;
  e = testing::CatchInputError([&] {
    SampleIrregularity(Spec({HarmonicComponent{}, d}), 0.0, 0.1, 10);
  });
  EXPECT_EQ(e.where(), "irregularity component 1");
  EXPECT_THAT(e.what(), HasSubstr("length"));

  SpectrumComponent s = Spectrum(IrregularitySpectrum::kFra1, 80.0, 2.0);
  e = testing::CatchInputError(
      [&] { SampleIrregularity(Spec({s}), 0.0, 0.1, 10); });
  EXPECT_THAT(e.what(), HasSubstr("shortest < longest"));
}

TEST(SampleIrregularity, NotesUnresolvedHarmonicAndDip) {
  HarmonicComponent h;
  h.amplitude = 1e-4;
  h.wavelength = 0.03;
  DipComponent d;
  d.depth = 1e-3;
  d.length = 0.01;
  std::vector<std::string> notes;
  SampleIrregularity(Spec({h, d}), 0.0, 0.02, 10, &notes);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_THAT(notes[0], HasSubstr("harmonic"));
  EXPECT_THAT(notes[1], HasSubstr("dip"));
}

}  // namespace irregularity_test
}  // namespace railid
