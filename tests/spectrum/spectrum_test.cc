// SPDX-License-Identifier: MIT
// The certified spectrum of the bundled parameter sets, cross-checked three
// ways: the paper's own 6x6 characteristic function (eq. 20, corrected) has
// the same zeros, continuation from the rigid-track limit lands on them, and
// the rigid-rail vehicle modes are recognisable in them.
#include "railid/spectrum/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "railid/coupled/characteristic.h"
#include "railid/io/params_json.h"
#include "railid/vehicle/vehicle_modes.h"
#include "testing/test_util.h"

namespace railid {
namespace spectrum_test {

constexpr double kSameZero = 1e-9;  // issue: both functions' zeros to 1e-9

std::vector<std::string> DatasetFiles() {
  return testing::BundledParameterFiles();
}

/// Newton w <- w - 1/(D'/D) on f from w0; returns the last iterate.
std::complex<double> Newton(const AnalyticFunction& f, std::complex<double> w) {
  for (int i = 0; i < 50; ++i) {
    const AnalyticSample s = f(w);
    if (!s.ok) break;
    const std::complex<double> step = 1.0 / s.log_derivative;
    w -= step;
    if (std::abs(step) < 1e-14 * std::abs(w)) break;
  }
  return w;
}

const CoupledMode* Nearest(const Spectrum& s, std::complex<double> w) {
  const CoupledMode* best = nullptr;
  for (const CoupledMode& m : s.modes) {
    if (!best || std::abs(m.w - w) < std::abs(best->w - w)) best = &m;
  }
  return best;
}

TEST(Spectrum, CertifiedAndStableOnEveryBundledSet) {
  for (const std::string& file : DatasetFiles()) {
    const Spectrum s = ComputeSpectrum(LoadParametersFile(file));
    EXPECT_TRUE(s.certified) << file << ": " << s.message;
    EXPECT_EQ(s.found_count, s.certified_count) << file;
    // The ten vehicle pairs (carbody and bogie bounce/pitch, four wheelsets
    // on the track near P2), counted with multiplicity.
    int count = 0;
    for (const CoupledMode& m : s.modes) count += m.multiplicity;
    EXPECT_EQ(count, 10) << file;
    for (const CoupledMode& m : s.modes) {
      EXPECT_LT(m.w.real(), 0.0) << file << " " << m.name << " " << m.w;
      EXPECT_GE(m.frequency_hz, 0.0);
    }
  }
}

TEST(Spectrum, PaperCharacteristicFunctionHasTheSameZeros) {
  for (const std::string& file : DatasetFiles()) {
    const Parameters<double> p = LoadParametersFile(file);
    const CoupledModel model = BuildCoupledModel(p);
    const AnalyticFunction paper = [&](std::complex<double> w) {
      return EvaluatePaper6x6(model, w);
    };
    for (const CoupledMode& m : ComputeSpectrum(p).modes) {
      if (m.multiplicity > 1) continue;  // Newton is linear at multiple zeros
      const std::complex<double> w = Newton(paper, m.w);
      EXPECT_LE(std::abs(w - m.w), kSameZero * std::abs(m.w))
          << file << " " << m.name << " " << m.w << " vs paper " << w;
    }
  }
}

TEST(Spectrum, ContinuationFromTheRigidTrackLimitLandsOnTheFoundZeros) {
  // s and EI scaled by 1e6 make the track rigid: the zeros start at the
  // vehicle's rigid-rail eigenvalues and are followed down to the real track.
  for (const std::string& file : DatasetFiles()) {
    const Parameters<double> p = LoadParametersFile(file);
    const Spectrum spectrum = ComputeSpectrum(p);
    for (const VehicleMode& rigid : RigidTrackModes(p)) {
      std::complex<double> w = rigid.lambda;
      for (int step = 0; step <= 40; ++step) {
        const double factor = std::pow(1e6, 1.0 - step / 40.0);
        Parameters<double> scaled = p;
        scaled.track.s *= factor;
        scaled.track.E *= factor;
        const CoupledModel model = BuildCoupledModel(scaled);
        w = Newton(
            [&](std::complex<double> z) { return EvaluateCoupled(model, z); },
            w);
      }
      if (w.imag() > 2 * M_PI * 250.0) continue;  // left the band
      const CoupledMode* m = Nearest(spectrum, w);
      ASSERT_NE(m, nullptr);
      EXPECT_LE(std::abs(m->w - w), 1e-7 * std::abs(w))
          << file << ": " << rigid.name << " " << rigid.natural_frequency_hz
          << " Hz -> " << w << ", nearest found " << m->w;
    }
  }
}

TEST(Spectrum, ManchesterCoachModesAreNamedAndNearTheRigidRailValues) {
  const Spectrum s = ComputeSpectrum(LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json"));
  auto first = [&](const std::string& name) -> const CoupledMode* {
    for (const CoupledMode& m : s.modes) {
      if (m.name == name) return &m;
    }
    return nullptr;
  };
  // Damped frequencies Im w / 2 pi; rigid-rail natural frequencies 1.079 and
  // 1.309 Hz with zeta 0.134, 0.162 give damped 1.069 and 1.292 Hz.
  const CoupledMode* bounce = first("carbody_bounce");
  const CoupledMode* pitch = first("carbody_pitch");
  ASSERT_NE(bounce, nullptr);
  ASSERT_NE(pitch, nullptr);
  EXPECT_NEAR(bounce->frequency_hz, 1.069, 0.02 * 1.069);
  EXPECT_NEAR(pitch->frequency_hz, 1.292, 0.02 * 1.292);
  EXPECT_NE(first("bogie_bounce"), nullptr);
  EXPECT_NE(first("wheelset_bounce"), nullptr);
  // Shapes are normalised to 1 on the dominant coordinate.
  EXPECT_NEAR(std::abs(bounce->shape[kCarbodyZ]), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(pitch->shape[kCarbodyPsi]), 1.0, 1e-12);
}

TEST(Spectrum, NoFalseZeroOnTheCutOfASoftTrack) {
  // Soft, heavy track (issue example): rhoA = 700 kg/m, s = 4e7 N/m^2,
  // k = 2e5 N s/m^2, so -k/(2 rhoA) = -142.9 1/s. With roots labelled by the
  // sign of Re lambda, D jumps along half-lines left of that line and a naive
  // search reports false zeros there (one near 30 Hz).
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  p.track.A = 700.0 / p.track.rho;
  p.track.s = 4e7;
  p.track.k = 2e5;
  const double line = -p.track.k / (2 * 700.0);
  const Spectrum right = ComputeSpectrum(p);
  EXPECT_TRUE(right.certified) << right.message;
  EXPECT_NEAR(right.pinch_abscissa, line, 1e-9 * std::abs(line));
  EXPECT_GT(right.region.re_min, line);
  // A box straddling the line: every zero reported must be a genuine zero of
  // the continued D (Newton on the paper's function stays there), and any
  // zero that is reported lies right of the cut; never a zero on it.
  SpectrumOptions straddle;
  straddle.re_min = 2.0 * line;
  straddle.fmax_hz = 100.0;
  const Spectrum s = ComputeSpectrum(p, straddle);
  const CoupledModel model = BuildCoupledModel(p);
  const AnalyticFunction paper = [&](std::complex<double> w) {
    return EvaluatePaper6x6(model, w);
  };
  for (const CoupledMode& m : s.modes) {
    EXPECT_GT(m.w.real(), line) << "zero reported left of sigma_p: " << m.w;
    if (m.multiplicity == 1) {
      EXPECT_LE(std::abs(Newton(paper, m.w) - m.w), kSameZero * std::abs(m.w))
          << m.w;
    }
  }
  // The straddling box contains branch cuts, so it cannot be certified as a
  // whole; a certified answer would have to agree with the right-hand region.
  if (s.certified) {
    int right_count = 0;
    for (const CoupledMode& m : right.modes) {
      if (m.frequency_hz <= 100.0) right_count += m.multiplicity;
    }
    EXPECT_EQ(s.found_count, right_count);
  }
}

}  // namespace spectrum_test
}  // namespace railid
