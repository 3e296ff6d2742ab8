// SPDX-License-Identifier: MIT
// Rail irregularities r(x) [m] (positive downward, docs/conventions.md) as
// sums of components: random profiles from a PSD (spectra.h), a single
// harmonic, an isolated cosine dip, periodic dipped joints and a measured
// profile read from a file. `SampleIrregularity` turns a specification into
// the sampled profile that record synthesis and the dataset format use.
#ifndef RAILID_IRREGULARITY_IRREGULARITY_H_
#define RAILID_IRREGULARITY_IRREGULARITY_H_

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "railid/irregularity/spectra.h"

namespace railid {

/// How a sampled profile is read between its points (docs/dataset-format.md).
enum class ProfileInterpolation {
  kLinear,       ///< piecewise linear ("linear", EvaluateProfile)
  kBandLimited,  ///< band-limited ("bandlimited", band_limited_profile.h)
};

/// "linear" or "bandlimited", the names of the file formats.
const char* ProfileInterpolationName(ProfileInterpolation interpolation);

/// r(x_start + j dx) = values[j], j = 0..n-1 [m]. Between grid points the
/// profile is linear (EvaluateProfile) or band-limited (BandLimitedProfile),
/// as `interpolation` declares; the consumers that sample it (record
/// synthesis, the fit, the FE engine) honour the declaration.
struct SampledProfile {
  double x_start = 0.0;        ///< position of values[0] [m]
  double dx = 0.0;             ///< grid spacing, > 0 [m]
  std::vector<double> values;  ///< rail-top irregularity [m]
  ProfileInterpolation interpolation = ProfileInterpolation::kLinear;

  /// Position of the last sample, x_start + (n - 1) dx [m].
  double x_end() const;
};

/// Piecewise-linear interpolation of `profile` at x (whatever its
/// `interpolation`); exact at grid points
/// (x = x_start + j dx gives values[j] bit for bit when j dx is exact).
/// RAILID_CHECKs x_start <= x <= x_end (callers check coverage first and
/// report shortfalls as input errors).
double EvaluateProfile(const SampledProfile& profile, double x);

/// dr/dx of EvaluateProfile's interpolant at x [m/m]: the slope of the
/// segment holding x (the one to the right at a grid point), 0 outside
/// [x_start, x_end]. The exact derivative of the interpolated value wherever
/// x is not a grid point.
double ProfileSlope(const SampledProfile& profile, double x);

/// A random profile with a PSD of spectra.h, restricted to a wavelength band.
struct SpectrumComponent {
  IrregularitySpectrum spectrum = IrregularitySpectrum::kGermanLow;
  /// Shortest and longest wavelength [m]; NaN: the spectrum's own band
  /// (DefaultWavelengthBand: 0.5-80 m German, 1.524-304.8 m FRA,
  /// 3 mm-0.5 m rail roughness), so that no spectrum gets another's band.
  double wavelength_min = std::numeric_limits<double>::quiet_NaN();
  double wavelength_max = std::numeric_limits<double>::quiet_NaN();
  double scale = 1.0;    ///< multiplies the PSD (amplitude sqrt)
  int harmonics = 2000;  ///< terms of the spectral sum
};

/// r(x) = amplitude cos(2 pi x / wavelength + phase).
struct HarmonicComponent {
  double amplitude = 0.0;   ///< [m]
  double wavelength = 1.0;  ///< [m]
  double phase = 0.0;       ///< [rad]
};

/// An isolated cosine dip centred at x_center: r = depth (1 + cos(2 pi (x -
/// x_center) / length)) / 2 for |x - x_center| < length / 2, else 0.
struct DipComponent {
  double x_center = 0.0;  ///< [m]
  double depth = 0.0;     ///< positive = dip (rail top lower) [m]
  double length = 1.0;    ///< total length of the dip [m]
};

/// Dipped rail joints: the cosine dip of DipComponent at x_first + n spacing
/// for every integer n (jointed track, rail length `spacing`).
struct JointsComponent {
  double x_first = 0.0;   ///< position of one joint [m]
  double spacing = 25.0;  ///< rail length, > length [m]
  double depth = 0.0;     ///< [m]
  double length = 1.0;    ///< [m]
};

/// A measured profile (linear between its points); zero outside unless the
/// sample grid must be covered (SampleIrregularity reports a shortfall).
struct ProfileComponent {
  std::string file;       ///< where it came from (for messages)
  std::vector<double> x;  ///< strictly increasing positions [m]
  std::vector<double> r;  ///< irregularity at x [m]
};

using IrregularityComponent = std::variant<SpectrumComponent,
                                           HarmonicComponent,
                                           DipComponent,
                                           JointsComponent,
                                           ProfileComponent>;

/// The sum of its components. Random components k = 0, 1, ... use the seed
/// seed + k (in the order they appear), so a spec reproduces exactly.
struct IrregularitySpec {
  std::vector<IrregularityComponent> components;
  uint64_t seed = 1;
};

/// Samples the spec on x_start + j dx, j < n. Random components are drawn on
/// the grid anchored at x = 0 (so the same seed gives the same r(x) whatever
/// the window), evaluated by GenerateProfile's spectral sum; the other
/// components exactly. Wavelengths shorter than 2 dx cannot be represented:
/// such parts of a band are dropped and `notes` (may be null) gets one line
/// per dropped part, for the caller to print. A ProfileComponent must cover
/// [x_start, x_start + (n-1) dx]; otherwise InputError naming its file and
/// the shortfall in metres.
SampledProfile SampleIrregularity(const IrregularitySpec& spec,
                                  double x_start,
                                  double dx,
                                  std::size_t n,
                                  std::vector<std::string>* notes = nullptr);

/// An irregularity as given: sampled, or a specification to generate it
/// from (the input of `identify simulate`; file form io/irregularity_json.h).
using IrregularityInput = std::variant<SampledProfile, IrregularitySpec>;

}  // namespace railid

#endif  // RAILID_IRREGULARITY_IRREGULARITY_H_
