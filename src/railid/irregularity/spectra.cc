// SPDX-License-Identifier: MIT
// Track irregularity spectra (see spectra.h; physics-references.md sec. 3).
#include "railid/irregularity/spectra.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/core/error.h"

namespace railid {
namespace {

// German (DB / ORE B176) vertical profile [m^2 rad/m], [rad/m].
constexpr double kGermanAvLow = 4.032e-7;
constexpr double kGermanAvHigh = 1.080e-6;
constexpr double kGermanOmegaC = 0.8246;
constexpr double kGermanOmegaR = 0.0206;

// US FRA (Hamid & Yang 1981); A_v in cm^2 rad/m, converted with kCm2ToM2.
constexpr double kFraK = 0.25;
constexpr double kFraOmegaC = 0.8245;
constexpr double kCm2ToM2 = 1e-4;
constexpr double kFraAvCm2[6] = {
    1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};

// Rail roughness after Sato (1977) [m^2 (rad/m)^2] (spectra.h).
constexpr double kRailRoughnessA = 4.15e-8;

// Default (source validity) wavelength bands [m].
constexpr double kGermanBand[2] = {0.5, 80.0};
constexpr double kFraBand[2] = {1.524, 304.8};  // 5-1000 ft
constexpr double kRailRoughnessBand[2] = {0.003, 0.5};

// Quadrature: relative tolerance of IrregularityRms's integral, number of
// initial panels in log Omega and the recursion depth limit.
constexpr double kQuadratureTolerance = 1e-10;
constexpr int kInitialPanels = 32;
constexpr int kMaxDepth = 40;

// GenerateProfileAt evaluates each term on blocks of kBlockLength samples.
// At a block start the phasor A e^{i theta} is computed with exact cos/sin;
// inside the block it is rotated by e^{i Omega kTableLength dx} once per
// sub-block of kTableLength samples, and the samples of a sub-block are
// Re(phasor * table[l]), table[l] = e^{i Omega l dx} (exact cos/sin). The
// rotation drift stays below ~ (kBlockLength / kTableLength) eps, and the
// sub-block loop has no dependency chain, so it vectorises. Terms are taken
// kChunkTerms at a time so that their tables (kChunkTerms * kTableLength *
// 16 bytes) stay in the L2 cache while a block of z stays in L1.
constexpr std::size_t kTableLength = 64;
constexpr std::size_t kBlockLength = 32 * kTableLength;
constexpr std::size_t kChunkTerms = 128;
// Terms added to z per pass over a sub-block (fewer loads and stores of z).
constexpr int kTermsPerPass = 4;

int FraClassIndex(IrregularitySpectrum spectrum) {
  switch (spectrum) {
    case IrregularitySpectrum::kFra1:
      return 0;
    case IrregularitySpectrum::kFra2:
      return 1;
    case IrregularitySpectrum::kFra3:
      return 2;
    case IrregularitySpectrum::kFra4:
      return 3;
    case IrregularitySpectrum::kFra5:
      return 4;
    case IrregularitySpectrum::kFra6:
      return 5;
    default:
      return -1;
  }
}

// Omega band [rad/m] of a wavelength band [m], validated.
void OmegaBand(double wavelength_min,
               double wavelength_max,
               double* omega_min,
               double* omega_max) {
  if (!(std::isfinite(wavelength_min) && std::isfinite(wavelength_max) &&
        wavelength_min > 0.0 && wavelength_max > wavelength_min)) {
    std::ostringstream what;
    what << "expected 0 < wavelength_min < wavelength_max [m], got "
         << wavelength_min << " and " << wavelength_max;
    throw InputError("", "wavelength band", what.str());
  }
  *omega_min = 2.0 * kPi / wavelength_max;
  *omega_max = 2.0 * kPi / wavelength_min;
}

// Integrand in u = ln Omega: S(e^u) e^u.
struct LogIntegrand {
  IrregularitySpectrum spectrum;
  double operator()(double u) const {
    const double omega = std::exp(u);
    return IrregularityPsd(spectrum, omega) * omega;
  }
};

double AdaptiveSimpson(const LogIntegrand& f,
                       double a,
                       double b,
                       double fa,
                       double fm,
                       double fb,
                       double whole,
                       double tolerance,
                       int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m);
  const double rm = 0.5 * (m + b);
  const double flm = f(lm);
  const double frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  const double delta = left + right - whole;
  if (depth >= kMaxDepth || std::abs(delta) <= 15.0 * tolerance) {
    return left + right + delta / 15.0;
  }
  return AdaptiveSimpson(
             f, a, m, fa, flm, fm, left, 0.5 * tolerance, depth + 1) +
         AdaptiveSimpson(
             f, m, b, fm, frm, fb, right, 0.5 * tolerance, depth + 1);
}

// The terms of one chunk: Omega_k, A_k, phi_k, the sub-block tables
// e^{i Omega_k l dx} (l < kTableLength) and the sub-block rotations
// e^{i Omega_k kTableLength dx}.
struct ChunkTables {
  std::vector<double> omega, amplitude, phi;
  std::vector<double> table_cos, table_sin;
  std::vector<double> step_cos, step_sin;

  void Fill(const double* omega_in,
            const double* amplitude_in,
            const double* phi_in,
            std::size_t count,
            double dx) {
    omega.assign(omega_in, omega_in + count);
    amplitude.assign(amplitude_in, amplitude_in + count);
    phi.assign(phi_in, phi_in + count);
    table_cos.resize(count * kTableLength);
    table_sin.resize(count * kTableLength);
    step_cos.resize(count);
    step_sin.resize(count);
    for (std::size_t c = 0; c < count; ++c) {
      for (std::size_t l = 0; l < kTableLength; ++l) {
        const double angle = omega[c] * dx * static_cast<double>(l);
        table_cos[c * kTableLength + l] = std::cos(angle);
        table_sin[c * kTableLength + l] = std::sin(angle);
      }
      const double step = omega[c] * dx * static_cast<double>(kTableLength);
      step_cos[c] = std::cos(step);
      step_sin[c] = std::sin(step);
    }
  }
};

// Adds the kTerms terms c, c + 1, ... of `tables` to the `length` <=
// kBlockLength samples z_block[j] at x_anchor + j dx. Rotations are written out
// in reals (std::complex's operator* takes the slow Annex G path under strict
// IEEE semantics).
template <int kTerms>
void AddTermsToBlock(const ChunkTables& tables,
                     std::size_t c,
                     double x_anchor,
                     std::size_t length,
                     double* z_block) {
  double re[kTerms], im[kTerms];
  const double* tc[kTerms];
  const double* ts[kTerms];
  for (int t = 0; t < kTerms; ++t) {
    const std::size_t k = c + t;
    const double theta = tables.omega[k] * x_anchor + tables.phi[k];
    re[t] = tables.amplitude[k] * std::cos(theta);
    im[t] = tables.amplitude[k] * std::sin(theta);
    tc[t] = tables.table_cos.data() + k * kTableLength;
    ts[t] = tables.table_sin.data() + k * kTableLength;
  }
  for (std::size_t sub = 0; sub < length; sub += kTableLength) {
    double* const zs = z_block + sub;
    const std::size_t count = std::min(kTableLength, length - sub);
    for (std::size_t l = 0; l < count; ++l) {
      double sum = re[0] * tc[0][l] - im[0] * ts[0][l];
      for (int t = 1; t < kTerms; ++t) {
        sum += re[t] * tc[t][l] - im[t] * ts[t][l];
      }
      zs[l] += sum;
    }
    for (int t = 0; t < kTerms; ++t) {
      const std::size_t k = c + t;
      const double next_re =
          re[t] * tables.step_cos[k] - im[t] * tables.step_sin[k];
      im[t] = re[t] * tables.step_sin[k] + im[t] * tables.step_cos[k];
      re[t] = next_re;
    }
  }
}

}  // namespace

double IrregularityPsd(IrregularitySpectrum spectrum, double omega) {
  const double omega2 = omega * omega;
  switch (spectrum) {
    case IrregularitySpectrum::kGermanLow:
    case IrregularitySpectrum::kGermanHigh: {
      const double av = spectrum == IrregularitySpectrum::kGermanLow
                            ? kGermanAvLow
                            : kGermanAvHigh;
      const double c2 = kGermanOmegaC * kGermanOmegaC;
      const double r2 = kGermanOmegaR * kGermanOmegaR;
      return av * c2 / ((omega2 + r2) * (omega2 + c2));
    }
    case IrregularitySpectrum::kRailRoughness:
      return kRailRoughnessA / (omega2 * omega);
    default: {
      const int index = FraClassIndex(spectrum);
      RAILID_CHECK(index >= 0,
                   "unknown spectrum " << static_cast<int>(spectrum));
      const double av = kFraAvCm2[index] * kCm2ToM2;
      const double c2 = kFraOmegaC * kFraOmegaC;
      return kFraK * av * c2 / (omega2 * (omega2 + c2));
    }
  }
}

const char* ToString(IrregularitySpectrum spectrum) {
  switch (spectrum) {
    case IrregularitySpectrum::kGermanLow:
      return "german_low";
    case IrregularitySpectrum::kGermanHigh:
      return "german_high";
    case IrregularitySpectrum::kFra1:
      return "fra_1";
    case IrregularitySpectrum::kFra2:
      return "fra_2";
    case IrregularitySpectrum::kFra3:
      return "fra_3";
    case IrregularitySpectrum::kFra4:
      return "fra_4";
    case IrregularitySpectrum::kFra5:
      return "fra_5";
    case IrregularitySpectrum::kFra6:
      return "fra_6";
    case IrregularitySpectrum::kRailRoughness:
      return "rail_roughness";
  }
  return "unknown";
}

const std::vector<IrregularitySpectrum>& AllIrregularitySpectra() {
  static const std::vector<IrregularitySpectrum> kAll = {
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
  return kAll;
}

bool IrregularitySpectrumFromString(const std::string& name,
                                    IrregularitySpectrum* spectrum) {
  for (IrregularitySpectrum candidate : AllIrregularitySpectra()) {
    if (name == ToString(candidate)) {
      *spectrum = candidate;
      return true;
    }
  }
  return false;
}

void DefaultWavelengthBand(IrregularitySpectrum spectrum,
                           double* wavelength_min,
                           double* wavelength_max) {
  const double* band = kFraBand;
  if (spectrum == IrregularitySpectrum::kGermanLow ||
      spectrum == IrregularitySpectrum::kGermanHigh) {
    band = kGermanBand;
  } else if (spectrum == IrregularitySpectrum::kRailRoughness) {
    band = kRailRoughnessBand;
  } else {
    RAILID_CHECK(FraClassIndex(spectrum) >= 0,
                 "unknown spectrum " << static_cast<int>(spectrum));
  }
  *wavelength_min = band[0];
  *wavelength_max = band[1];
}

double IrregularityRms(IrregularitySpectrum spectrum,
                       double wavelength_min,
                       double wavelength_max) {
  double omega_min = 0.0;
  double omega_max = 0.0;
  OmegaBand(wavelength_min, wavelength_max, &omega_min, &omega_max);
  const LogIntegrand f{spectrum};
  const double u0 = std::log(omega_min);
  const double u1 = std::log(omega_max);
  const double h = (u1 - u0) / kInitialPanels;

  // Coarse composite Simpson sum for the scale of the absolute tolerance.
  std::vector<double> nodes(2 * kInitialPanels + 1);
  for (int i = 0; i <= 2 * kInitialPanels; ++i) {
    nodes[i] = f(u0 + 0.5 * h * i);
  }
  double coarse = 0.0;
  for (int p = 0; p < kInitialPanels; ++p) {
    coarse +=
        h / 6.0 * (nodes[2 * p] + 4.0 * nodes[2 * p + 1] + nodes[2 * p + 2]);
  }
  const double panel_tolerance =
      kQuadratureTolerance * std::abs(coarse) / kInitialPanels;
  double integral = 0.0;
  for (int p = 0; p < kInitialPanels; ++p) {
    const double a = u0 + h * p;
    const double b = (p + 1 == kInitialPanels) ? u1 : a + h;
    const double fa = nodes[2 * p];
    const double fm = nodes[2 * p + 1];
    const double fb = nodes[2 * p + 2];
    const double whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    integral += AdaptiveSimpson(f, a, b, fa, fm, fb, whole, panel_tolerance, 0);
  }
  return std::sqrt(integral);
}

std::vector<double> GenerateProfile(IrregularitySpectrum spectrum,
                                    double wavelength_min,
                                    double wavelength_max,
                                    double dx,
                                    std::size_t n,
                                    uint64_t seed,
                                    int components) {
  return GenerateProfileAt(spectrum,
                           wavelength_min,
                           wavelength_max,
                           /*x_start=*/0.0,
                           dx,
                           n,
                           seed,
                           components,
                           /*scale=*/1.0);
}

std::vector<double> GenerateProfileAt(IrregularitySpectrum spectrum,
                                      double wavelength_min,
                                      double wavelength_max,
                                      double x_start,
                                      double dx,
                                      std::size_t n,
                                      uint64_t seed,
                                      int components,
                                      double scale) {
  double omega_min = 0.0;
  double omega_max = 0.0;
  OmegaBand(wavelength_min, wavelength_max, &omega_min, &omega_max);
  if (!std::isfinite(x_start)) {
    std::ostringstream what;
    what << "expected a finite x_start [m], got " << x_start;
    throw InputError("", "x_start", what.str());
  }
  if (!(std::isfinite(dx) && dx > 0.0)) {
    std::ostringstream what;
    what << "expected dx > 0 [m], got " << dx;
    throw InputError("", "dx", what.str());
  }
  if (n > 0 && !std::isfinite(x_start + dx * static_cast<double>(n - 1))) {
    std::ostringstream what;
    what << "the grid end x_start + (n - 1) dx is not finite (x_start = "
         << x_start << " m, dx = " << dx << " m, n = " << n << ")";
    throw InputError("", "dx", what.str());
  }
  if (components < 1) {
    std::ostringstream what;
    what << "expected at least 1 component, got " << components;
    throw InputError("", "components", what.str());
  }
  if (!(std::isfinite(scale) && scale > 0.0)) {
    std::ostringstream what;
    what << "expected a positive PSD scale (dimensionless), got " << scale;
    throw InputError("", "scale", what.str());
  }

  // The terms, drawn in order k = 0, 1, ... (one engine output each).
  const std::size_t terms = static_cast<std::size_t>(components);
  std::mt19937_64 engine(seed);
  constexpr double kTwoPow53Inverse = 1.0 / 9007199254740992.0;  // 2^-53
  const double d_omega = (omega_max - omega_min) / components;
  std::vector<double> omega(terms), amplitude(terms), phi(terms);
  for (std::size_t k = 0; k < terms; ++k) {
    omega[k] = omega_min + (static_cast<double>(k) + 0.5) * d_omega;
    amplitude[k] =
        std::sqrt(2.0 * scale * IrregularityPsd(spectrum, omega[k]) * d_omega);
    const double u = static_cast<double>(engine() >> 11) * kTwoPow53Inverse;
    phi[k] = 2.0 * kPi * u;
  }

  std::vector<double> z(n, 0.0);
  if (n == 0) return z;
  ChunkTables tables;
  for (std::size_t chunk = 0; chunk < terms; chunk += kChunkTerms) {
    const std::size_t chunk_terms = std::min(kChunkTerms, terms - chunk);
    tables.Fill(omega.data() + chunk,
                amplitude.data() + chunk,
                phi.data() + chunk,
                chunk_terms,
                dx);
    for (std::size_t block = 0; block < n; block += kBlockLength) {
      const std::size_t length = std::min(n - block, kBlockLength);
      const double x_anchor = x_start + dx * static_cast<double>(block);
      double* const z_block = z.data() + block;
      std::size_t c = 0;
      for (; c + kTermsPerPass <= chunk_terms; c += kTermsPerPass) {
        AddTermsToBlock<kTermsPerPass>(tables, c, x_anchor, length, z_block);
      }
      for (; c < chunk_terms; ++c) {
        AddTermsToBlock<1>(tables, c, x_anchor, length, z_block);
      }
    }
  }
  return z;
}

}  // namespace railid
