// SPDX-License-Identifier: MIT
// Track irregularity spectra against physics-references.md secs. 3.1-3.2:
// the [derived] point values and rms tables for the German (DB / ORE B176;
// Guo et al. 2012, TTB-2D) and US FRA (Hamid & Yang 1981, TTB-2D) vertical
// profile PSDs, the Sato (1977) rail roughness A / Omega^3 (A = 4.15e-8 m^2
// (rad/m)^2, as in Zhai, Vehicle-Track Coupled Dynamics), independent
// closed-form antiderivatives of all three forms, an independent direct
// evaluation of the spectral-representation sum (documented phase mapping),
// and the sample rms of long random profiles.
#include "railid/irregularity/spectra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "railid/core/error.h"

namespace railid {
namespace spectra_test {

constexpr double kPi = 3.14159265358979323846;
// The 5-digit point values of physics-references.md 3.1-3.2 (rounding).
constexpr double kPointValueTolerance = 1e-4;
// Against the formulas typed in here from the reference (relative).
constexpr double kFormulaTolerance = 1e-14;
// rms tables are printed to 3 significant digits in mm: half a unit of the
// last printed digit, 0.005 mm for x.xx entries, 0.05 mm for xx.x entries
// (e.g. FRA class 5, 1.524-304.8 m: 15.628 mm is printed as 15.6). [m]
double RmsTableTolerance(int printed_decimals) {
  return 0.5e-3 * std::pow(10.0, -printed_decimals);
}
// Quadrature against the closed-form integral (relative, on the integral).
constexpr double kQuadratureTolerance = 1e-10;
// Sample rms of a long random profile against IrregularityRms (relative).
constexpr double kSamplingTolerance = 0.05;
// Library profile against the direct sum with std::cos (absolute, in units
// of the sum of the amplitudes).
constexpr double kDirectSumTolerance = 1e-12;
// GenerateProfileAt against GenerateProfile on the same positions (absolute,
// in units of the sum of the amplitudes): rounding of x and of the phasor
// rotation only.
constexpr double kWindowTolerance = 1e-14;
// Sato's rail roughness constant [m^2 (rad/m)^2] (good-quality rail).
constexpr double kSatoA = 4.15e-8;

const IrregularitySpectrum kAllSpectra[] = {
    IrregularitySpectrum::kGermanLow,
    IrregularitySpectrum::kGermanHigh,
    IrregularitySpectrum::kFra1,
    IrregularitySpectrum::kFra2,
    IrregularitySpectrum::kFra3,
    IrregularitySpectrum::kFra4,
    IrregularitySpectrum::kFra5,
    IrregularitySpectrum::kFra6,
    IrregularitySpectrum::kRailRoughness,
};
const IrregularitySpectrum kFraClasses[] = {
    IrregularitySpectrum::kFra1,
    IrregularitySpectrum::kFra2,
    IrregularitySpectrum::kFra3,
    IrregularitySpectrum::kFra4,
    IrregularitySpectrum::kFra5,
    IrregularitySpectrum::kFra6,
};

// ----------------------------------------------------------------------------
// Independent helpers (no library code): constants from the reference tables.

bool IsGerman(IrregularitySpectrum s) {
  return s == IrregularitySpectrum::kGermanLow ||
         s == IrregularitySpectrum::kGermanHigh;
}

double ReferenceAv(IrregularitySpectrum s) {  // [m^2 rad/m]
  switch (s) {
    case IrregularitySpectrum::kGermanLow:
      return 4.032e-7;
    case IrregularitySpectrum::kGermanHigh:
      return 1.080e-6;
    case IrregularitySpectrum::kFra1:
      return 1.2107e-4;
    case IrregularitySpectrum::kFra2:
      return 1.0181e-4;
    case IrregularitySpectrum::kFra3:
      return 0.6816e-4;
    case IrregularitySpectrum::kFra4:
      return 0.5376e-4;
    case IrregularitySpectrum::kFra5:
      return 0.2095e-4;
    case IrregularitySpectrum::kFra6:
      return 0.0339e-4;
    case IrregularitySpectrum::kRailRoughness:
      return kSatoA;  // [m^2 (rad/m)^2]
  }
  return 0.0;
}

double ReferencePsd(IrregularitySpectrum s, double omega) {
  const double av = ReferenceAv(s);
  if (s == IrregularitySpectrum::kRailRoughness) {
    return av / (omega * omega * omega);
  }
  if (IsGerman(s)) {
    const double c = 0.8246, r = 0.0206;
    return av * c * c / ((omega * omega + r * r) * (omega * omega + c * c));
  }
  const double c = 0.8245;
  return 0.25 * av * c * c / (omega * omega * (omega * omega + c * c));
}

// Antiderivative of ReferencePsd by partial fractions:
//   German: A c^2/(c^2 - r^2) [atan(W/r)/r - atan(W/c)/c],
//   FRA:    k A [-1/W - atan(W/c)/c],
//   rail roughness: -A / (2 W^2).
double ReferenceAntiderivative(IrregularitySpectrum s, double omega) {
  const double av = ReferenceAv(s);
  if (s == IrregularitySpectrum::kRailRoughness) {
    return -av / (2.0 * omega * omega);
  }
  if (IsGerman(s)) {
    const double c = 0.8246, r = 0.0206;
    return av * c * c / (c * c - r * r) *
           (std::atan(omega / r) / r - std::atan(omega / c) / c);
  }
  const double c = 0.8245;
  return 0.25 * av * (-1.0 / omega - std::atan(omega / c) / c);
}

double ClosedFormVariance(IrregularitySpectrum s, double lmin, double lmax) {
  return ReferenceAntiderivative(s, 2.0 * kPi / lmin) -
         ReferenceAntiderivative(s, 2.0 * kPi / lmax);
}

double SampleRms(const std::vector<double>& z) {
  double mean = 0.0;
  for (double v : z) mean += v;
  mean /= static_cast<double>(z.size());
  double sum = 0.0;
  for (double v : z) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(z.size()));
}

// ----------------------------------------------------------------------------
// PSD values.

TEST(IrregularityPsd, GermanPointValuesMatchReference) {
  EXPECT_NEAR(
      IrregularityPsd(IrregularitySpectrum::kGermanLow, 0.1) / 3.8118e-5,
      1.0,
      kPointValueTolerance);
  EXPECT_NEAR(
      IrregularityPsd(IrregularitySpectrum::kGermanHigh, 0.1) / 1.0210e-4,
      1.0,
      kPointValueTolerance);
  EXPECT_NEAR(
      IrregularityPsd(IrregularitySpectrum::kGermanLow, 1.0) / 1.6313e-7,
      1.0,
      kPointValueTolerance);
  EXPECT_NEAR(
      IrregularityPsd(IrregularitySpectrum::kGermanHigh, 1.0) / 4.3694e-7,
      1.0,
      kPointValueTolerance);
}

TEST(IrregularityPsd, FraPointValuesMatchReference) {
  EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kFra6, 0.1) / 8.3521e-5,
              1.0,
              kPointValueTolerance);
  EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kFra6, 1.0) / 3.4298e-7,
              1.0,
              kPointValueTolerance);
  EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kFra4, 0.1) / 1.3245e-3,
              1.0,
              kPointValueTolerance);
  EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kFra4, 1.0) / 5.4390e-6,
              1.0,
              kPointValueTolerance);
}

TEST(IrregularityPsd, AllSpectraMatchReferenceFormulas) {
  for (IrregularitySpectrum s : kAllSpectra) {
    for (double omega : {0.01, 0.0785, 0.3, 0.8246, 2.0, 12.5, 100.0}) {
      const double expected = ReferencePsd(s, omega);
      EXPECT_NEAR(IrregularityPsd(s, omega) / expected, 1.0, kFormulaTolerance)
          << ToString(s) << " omega = " << omega;
    }
  }
}

TEST(IrregularityPsd, RailRoughnessIsSatoFormula) {
  // S(10 rad/m) = 4.15e-8 / 10^3 = 4.15e-11 m^2/(rad/m), by hand.
  EXPECT_NEAR(
      IrregularityPsd(IrregularitySpectrum::kRailRoughness, 10.0) / 4.15e-11,
      1.0,
      kFormulaTolerance);
  // Wavelength 0.1 m: Omega = 20 pi, S = A / (20 pi)^3.
  const double omega = 2.0 * kPi / 0.1;
  EXPECT_NEAR(IrregularityPsd(IrregularitySpectrum::kRailRoughness, omega) /
                  (kSatoA / std::pow(omega, 3)),
              1.0,
              kFormulaTolerance);
}

TEST(IrregularityPsd, FraClassesAreOrderedWorstToBest) {
  for (int i = 0; i + 1 < 6; ++i) {
    EXPECT_GT(IrregularityPsd(kFraClasses[i], 0.5),
              IrregularityPsd(kFraClasses[i + 1], 0.5));
  }
  EXPECT_GT(IrregularityPsd(IrregularitySpectrum::kGermanHigh, 0.5),
            IrregularityPsd(IrregularitySpectrum::kGermanLow, 0.5));
}

// ----------------------------------------------------------------------------
// rms.

TEST(IrregularityRms, GermanMatchesReferenceTable) {
  struct Row {
    IrregularitySpectrum s;
    double lmin, lmax, rms_mm;
    int decimals;
  };
  const Row rows[] = {
      {IrregularitySpectrum::kGermanLow, 0.5, 80.0, 2.07, 2},
      {IrregularitySpectrum::kGermanLow, 1.0, 120.0, 2.57, 2},
      {IrregularitySpectrum::kGermanLow, 1.0, 50.0, 1.58, 2},
      {IrregularitySpectrum::kGermanHigh, 0.5, 80.0, 3.39, 2},
      {IrregularitySpectrum::kGermanHigh, 1.0, 120.0, 4.21, 2},
      {IrregularitySpectrum::kGermanHigh, 1.0, 50.0, 2.58, 2},
  };
  for (const Row& row : rows) {
    EXPECT_NEAR(IrregularityRms(row.s, row.lmin, row.lmax),
                row.rms_mm * 1e-3,
                RmsTableTolerance(row.decimals))
        << ToString(row.s) << " " << row.lmin << "-" << row.lmax << " m";
  }
}

TEST(IrregularityRms, FraMatchesReferenceTable) {
  const double rms_long_mm[6] = {37.6, 34.5, 28.2, 25.0, 15.6, 6.29};
  const int long_decimals[6] = {1, 1, 1, 1, 1, 2};
  const double rms_short_mm[6] = {13.7, 12.6, 10.3, 9.15, 5.71, 2.30};
  const int short_decimals[6] = {1, 1, 1, 2, 2, 2};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(IrregularityRms(kFraClasses[i], 1.524, 304.8),
                rms_long_mm[i] * 1e-3,
                RmsTableTolerance(long_decimals[i]))
        << ToString(kFraClasses[i]) << " 1.524-304.8 m";
    EXPECT_NEAR(IrregularityRms(kFraClasses[i], 1.0, 50.0),
                rms_short_mm[i] * 1e-3,
                RmsTableTolerance(short_decimals[i]))
        << ToString(kFraClasses[i]) << " 1-50 m";
  }
}

TEST(IrregularityRms, MatchesClosedFormIntegral) {
  const double bands[][2] = {
      {0.5, 80.0}, {1.524, 304.8}, {1.0, 50.0}, {0.01, 1000.0}, {2.0, 2.5}};
  for (IrregularitySpectrum s : kAllSpectra) {
    for (const auto& band : bands) {
      const double rms = IrregularityRms(s, band[0], band[1]);
      const double expected = ClosedFormVariance(s, band[0], band[1]);
      EXPECT_NEAR(rms * rms / expected, 1.0, kQuadratureTolerance)
          << ToString(s) << " " << band[0] << "-" << band[1] << " m";
    }
  }
}

TEST(IrregularityRms, RailRoughnessMatchesClosedForm) {
  // Integral of A / Omega^3 over [2 pi / 0.5, 2 pi / 0.003]:
  //   A/2 (1/Omega1^2 - 1/Omega2^2) = 1.313962e-10 m^2, rms 11.4628 um
  // (computed by hand from the formula, 7 digits).
  const double omega1 = 2.0 * kPi / 0.5;
  const double omega2 = 2.0 * kPi / 0.003;
  const double variance =
      0.5 * kSatoA * (1.0 / (omega1 * omega1) - 1.0 / (omega2 * omega2));
  const double rms =
      IrregularityRms(IrregularitySpectrum::kRailRoughness, 0.003, 0.5);
  EXPECT_NEAR(rms * rms / variance, 1.0, kQuadratureTolerance);
  constexpr double kHandRms = 11.4628e-6;           // [m]
  constexpr double kHandRmsTolerance = 0.00005e-6;  // half the last digit
  EXPECT_NEAR(rms, kHandRms, kHandRmsTolerance);
}

TEST(DefaultWavelengthBand, MatchesSourceValidityBands) {
  struct Row {
    IrregularitySpectrum s;
    double lmin, lmax;
  };
  const Row rows[] = {
      {IrregularitySpectrum::kGermanLow, 0.5, 80.0},
      {IrregularitySpectrum::kGermanHigh, 0.5, 80.0},
      {IrregularitySpectrum::kFra1, 1.524, 304.8},
      {IrregularitySpectrum::kFra3, 1.524, 304.8},
      {IrregularitySpectrum::kFra6, 1.524, 304.8},
      {IrregularitySpectrum::kRailRoughness, 0.003, 0.5},
  };
  for (const Row& row : rows) {
    double lmin = 0.0, lmax = 0.0;
    DefaultWavelengthBand(row.s, &lmin, &lmax);
    EXPECT_EQ(lmin, row.lmin) << ToString(row.s);
    EXPECT_EQ(lmax, row.lmax) << ToString(row.s);
  }
  // FRA: 5 ft and 1000 ft.
  double lmin = 0.0, lmax = 0.0;
  DefaultWavelengthBand(IrregularitySpectrum::kFra4, &lmin, &lmax);
  EXPECT_NEAR(lmin, 5.0 * 0.3048, 1e-12);
  EXPECT_NEAR(lmax, 1000.0 * 0.3048, 1e-12);
}

TEST(IrregularityRms, RejectsInvalidBand) {
  const auto s = IrregularitySpectrum::kGermanLow;
  EXPECT_THROW(IrregularityRms(s, 0.0, 80.0), InputError);
  EXPECT_THROW(IrregularityRms(s, -1.0, 80.0), InputError);
  EXPECT_THROW(IrregularityRms(s, 80.0, 0.5), InputError);
  EXPECT_THROW(IrregularityRms(s, 5.0, 5.0), InputError);
  EXPECT_THROW(IrregularityRms(s, 0.5, std::nan("")), InputError);
}

// ----------------------------------------------------------------------------
// Random profiles.

TEST(GenerateProfile, SampleRmsMatchesSpectrumRms) {
  const std::size_t n = std::size_t{1} << 18;
  struct Case {
    IrregularitySpectrum s;
    double lmin, lmax, dx;
  };
  const Case cases[] = {
      {IrregularitySpectrum::kGermanLow, 0.5, 80.0, 0.05},
      {IrregularitySpectrum::kGermanHigh, 0.5, 80.0, 0.05},
      {IrregularitySpectrum::kFra6, 1.524, 304.8, 0.25},
  };
  for (const Case& c : cases) {
    const std::vector<double> z =
        GenerateProfile(c.s, c.lmin, c.lmax, c.dx, n, /*seed=*/12345);
    ASSERT_EQ(z.size(), n);
    const double expected = IrregularityRms(c.s, c.lmin, c.lmax);
    const double measured = SampleRms(z);
    EXPECT_NEAR(measured / expected, 1.0, kSamplingTolerance)
        << ToString(c.s) << ": sample rms " << measured << " m, spectrum "
        << expected << " m";
  }
}

TEST(GenerateProfile, MatchesDirectSpectralSum) {
  // The header's definition evaluated term by term with std::cos.
  const auto s = IrregularitySpectrum::kGermanHigh;
  const double lmin = 0.5, lmax = 80.0, dx = 0.1;
  const std::size_t n = 3000;
  const int components = 64;
  const uint64_t seed = 987654321;
  const std::vector<double> z =
      GenerateProfile(s, lmin, lmax, dx, n, seed, components);
  ASSERT_EQ(z.size(), n);

  const double omega_min = 2.0 * kPi / lmax;
  const double omega_max = 2.0 * kPi / lmin;
  const double d_omega = (omega_max - omega_min) / components;
  std::mt19937_64 engine(seed);
  std::vector<double> omega(components), amplitude(components), phi(components);
  double amplitude_sum = 0.0;
  for (int k = 0; k < components; ++k) {
    omega[k] = omega_min + (k + 0.5) * d_omega;
    amplitude[k] = std::sqrt(2.0 * ReferencePsd(s, omega[k]) * d_omega);
    phi[k] = 2.0 * kPi * std::ldexp(static_cast<double>(engine() >> 11), -53);
    amplitude_sum += amplitude[k];
  }
  double max_error = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double x = static_cast<double>(j) * dx;
    double expected = 0.0;
    for (int k = 0; k < components; ++k) {
      expected += amplitude[k] * std::cos(omega[k] * x + phi[k]);
    }
    max_error = std::max(max_error, std::abs(z[j] - expected));
  }
  EXPECT_LT(max_error, kDirectSumTolerance * amplitude_sum);
}

TEST(GenerateProfile, RailRoughnessSampleRmsMatchesClosedForm) {
  // dx = 1 mm < 0.003 m / 2; 2^19 samples (524 m) >> 2 pi / dOmega (6 m).
  const std::size_t n = std::size_t{1} << 19;
  const double lmin = 0.003, lmax = 0.5, dx = 0.001;
  const std::vector<double> z = GenerateProfile(
      IrregularitySpectrum::kRailRoughness, lmin, lmax, dx, n, /*seed=*/2024);
  const double omega1 = 2.0 * kPi / lmax;
  const double omega2 = 2.0 * kPi / lmin;
  const double expected = std::sqrt(
      0.5 * kSatoA * (1.0 / (omega1 * omega1) - 1.0 / (omega2 * omega2)));
  EXPECT_NEAR(SampleRms(z) / expected, 1.0, kSamplingTolerance)
      << "sample rms " << SampleRms(z) << " m, closed form " << expected
      << " m";
}

TEST(GenerateProfileAt, AtZeroEqualsGenerateProfile) {
  const auto s = IrregularitySpectrum::kGermanLow;
  const std::size_t n = 5000;
  const std::vector<double> a = GenerateProfile(s, 0.5, 80.0, 0.05, n, 42, 300);
  const std::vector<double> b =
      GenerateProfileAt(s, 0.5, 80.0, 0.0, 0.05, n, 42, 300, 1.0);
  ASSERT_EQ(a.size(), n);
  ASSERT_EQ(b.size(), n);
  for (std::size_t j = 0; j < n; ++j) EXPECT_EQ(a[j], b[j]) << j;
}

TEST(GenerateProfileAt, ShiftedWindowReproducesGenerateProfile) {
  // Window starting at sample 3001 of GenerateProfile's grid (not at a
  // re-anchoring boundary) and longer than one anchoring block.
  const auto s = IrregularitySpectrum::kGermanHigh;
  const double lmin = 0.5, lmax = 80.0, dx = 0.125;
  const int components = 500;
  const std::size_t offset = 3001, n = 7000;
  const std::vector<double> whole =
      GenerateProfile(s, lmin, lmax, dx, offset + n, 5, components);
  const std::vector<double> window =
      GenerateProfileAt(s, lmin, lmax, dx * offset, dx, n, 5, components, 1.0);
  ASSERT_EQ(window.size(), n);
  // Bound of |z|: sum of the amplitudes.
  const double d_omega = (2.0 * kPi / lmin - 2.0 * kPi / lmax) / components;
  double amplitude_sum = 0.0;
  for (int k = 0; k < components; ++k) {
    const double omega = 2.0 * kPi / lmax + (k + 0.5) * d_omega;
    amplitude_sum += std::sqrt(2.0 * ReferencePsd(s, omega) * d_omega);
  }
  double max_error = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    max_error = std::max(max_error, std::abs(window[j] - whole[offset + j]));
  }
  EXPECT_LT(max_error, kWindowTolerance * amplitude_sum);
}

TEST(GenerateProfileAt, MatchesDirectSumWithOffsetAndScale) {
  const auto s = IrregularitySpectrum::kRailRoughness;
  const double lmin = 0.003, lmax = 0.5, dx = 0.0013, x_start = -17.3;
  const double scale = 4.0;  // doubles every amplitude
  const std::size_t n = 2500;
  const int components = 40;
  const uint64_t seed = 77;
  const std::vector<double> z =
      GenerateProfileAt(s, lmin, lmax, x_start, dx, n, seed, components, scale);
  ASSERT_EQ(z.size(), n);
  const double omega_min = 2.0 * kPi / lmax;
  const double d_omega = (2.0 * kPi / lmin - omega_min) / components;
  std::mt19937_64 engine(seed);
  std::vector<double> omega(components), amplitude(components), phi(components);
  double amplitude_sum = 0.0;
  for (int k = 0; k < components; ++k) {
    omega[k] = omega_min + (k + 0.5) * d_omega;
    amplitude[k] = 2.0 * std::sqrt(2.0 * ReferencePsd(s, omega[k]) * d_omega);
    phi[k] = 2.0 * kPi * std::ldexp(static_cast<double>(engine() >> 11), -53);
    amplitude_sum += amplitude[k];
  }
  double max_error = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double x = x_start + static_cast<double>(j) * dx;
    double expected = 0.0;
    for (int k = 0; k < components; ++k) {
      expected += amplitude[k] * std::cos(omega[k] * x + phi[k]);
    }
    max_error = std::max(max_error, std::abs(z[j] - expected));
  }
  EXPECT_LT(max_error, kDirectSumTolerance * amplitude_sum);
}

TEST(GenerateProfileAt, RejectsInvalidArguments) {
  const auto s = IrregularitySpectrum::kGermanLow;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(GenerateProfileAt(s, 0.5, 80.0, inf, 0.05, 10, 1), InputError);
  EXPECT_THROW(GenerateProfileAt(s, 0.5, 80.0, 0.0, 0.05, 10, 1, 10, 0.0),
               InputError);
  EXPECT_THROW(GenerateProfileAt(s, 0.5, 80.0, 0.0, 0.05, 10, 1, 10, -1.0),
               InputError);
  EXPECT_THROW(GenerateProfileAt(s, 0.5, 80.0, 1e308, 1e307, 100, 1),
               InputError);
  EXPECT_TRUE(GenerateProfileAt(s, 0.5, 80.0, 3.0, 0.05, 0, 1).empty());
}

TEST(GenerateProfile, SameSeedGivesIdenticalProfile) {
  const auto s = IrregularitySpectrum::kFra4;
  const std::vector<double> a = GenerateProfile(s, 1.524, 304.8, 0.25, 4096, 7);
  const std::vector<double> b = GenerateProfile(s, 1.524, 304.8, 0.25, 4096, 7);
  EXPECT_EQ(a, b);
}

TEST(GenerateProfile, DifferentSeedsGiveDifferentProfiles) {
  const auto s = IrregularitySpectrum::kFra4;
  const std::vector<double> a = GenerateProfile(s, 1.524, 304.8, 0.25, 4096, 7);
  const std::vector<double> b = GenerateProfile(s, 1.524, 304.8, 0.25, 4096, 8);
  ASSERT_EQ(a.size(), b.size());
  std::size_t different = 0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j] != b[j]) ++different;
  }
  EXPECT_EQ(different, a.size());
}

TEST(GenerateProfile, EmptyAndRejectsInvalidArguments) {
  const auto s = IrregularitySpectrum::kGermanLow;
  EXPECT_TRUE(GenerateProfile(s, 0.5, 80.0, 0.05, 0, 1).empty());
  EXPECT_THROW(GenerateProfile(s, 0.5, 80.0, 0.0, 10, 1), InputError);
  EXPECT_THROW(GenerateProfile(s, 0.5, 80.0, -0.05, 10, 1), InputError);
  EXPECT_THROW(GenerateProfile(s, 80.0, 0.5, 0.05, 10, 1), InputError);
  EXPECT_THROW(GenerateProfile(s, 0.5, 80.0, 0.05, 10, 1, 0), InputError);
}

// ----------------------------------------------------------------------------
// Names.

TEST(IrregularitySpectrumName, RoundTrips) {
  const char* const names[] = {"german_low",
                               "german_high",
                               "fra_1",
                               "fra_2",
                               "fra_3",
                               "fra_4",
                               "fra_5",
                               "fra_6",
                               "rail_roughness"};
  int i = 0;
  for (IrregularitySpectrum s : kAllSpectra) {
    EXPECT_STREQ(ToString(s), names[i++]);
    IrregularitySpectrum parsed = IrregularitySpectrum::kFra1;
    if (s == IrregularitySpectrum::kFra1) parsed = IrregularitySpectrum::kFra6;
    ASSERT_TRUE(IrregularitySpectrumFromString(ToString(s), &parsed));
    EXPECT_EQ(parsed, s);
  }
}

TEST(IrregularitySpectrumName, AllSpectraListsEveryValueOnce) {
  const std::vector<IrregularitySpectrum>& all = AllIrregularitySpectra();
  ASSERT_EQ(all.size(), std::size(kAllSpectra));
  for (std::size_t i = 0; i < all.size(); ++i)
    EXPECT_EQ(all[i], kAllSpectra[i]);
}

TEST(IrregularitySpectrumName, RejectsUnknownNames) {
  IrregularitySpectrum parsed = IrregularitySpectrum::kFra3;
  for (const char* name : {"",
                           "german",
                           "German_low",
                           "fra_0",
                           "fra_7",
                           "fra6",
                           " fra_6",
                           "rail-roughness",
                           "roughness"}) {
    EXPECT_FALSE(IrregularitySpectrumFromString(name, &parsed)) << name;
    EXPECT_EQ(parsed, IrregularitySpectrum::kFra3);
  }
}

}  // namespace spectra_test
}  // namespace railid
