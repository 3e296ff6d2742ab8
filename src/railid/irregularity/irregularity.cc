// SPDX-License-Identifier: MIT
// Sampling an irregularity specification (irregularity.h,
// docs/irregularity.md): random components by GenerateProfileAt's spectral
// sum (phases anchored at x = 0), the deterministic ones exactly, measured
// profiles by linear interpolation.
#include "railid/irregularity/irregularity.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "railid/core/constants.h"
#include "railid/core/error.h"

namespace railid {
namespace {

// A measured profile may fall short of the sample grid by this much (relative
// to the magnitude of the grid's end positions, at least 1 m) before it is an
// error: positions computed as x_start + (n - 1) dx carry rounding.
constexpr double kCoverageSlack = 1e-9;

std::string ComponentLabel(std::size_t index) {
  return "irregularity component " + std::to_string(index);
}

[[noreturn]] void FailComponent(std::size_t index, const std::string& what) {
  throw InputError("", ComponentLabel(index), what);
}

// Checks that `value` is finite and, when `positive`, > 0.
void RequireNumber(std::size_t index,
                   const char* name,
                   double value,
                   bool positive,
                   const char* unit) {
  if (std::isfinite(value) && (!positive || value > 0.0)) return;
  std::ostringstream what;
  what << name << " = " << value << " is not valid: expected "
       << (positive ? "a positive number" : "a finite number") << " in "
       << unit;
  FailComponent(index, what.str());
}

// The cosine dip of depth `depth` and total length `length` at distance d
// from its centre.
double CosineDip(double d, double depth, double length) {
  if (!(std::abs(d) < 0.5 * length)) return 0.0;
  return 0.5 * depth * (1.0 + std::cos(2.0 * kPi * d / length));
}

double GridPosition(double x_start, double dx, std::size_t j) {
  return x_start + dx * static_cast<double>(j);
}

void AddSpectrum(SpectrumComponent c,
                 std::size_t index,
                 uint64_t seed,
                 double x_start,
                 double dx,
                 std::size_t n,
                 std::vector<double>* values,
                 std::vector<std::string>* notes) {
  double band_min = 0.0, band_max = 0.0;
  DefaultWavelengthBand(c.spectrum, &band_min, &band_max);
  if (std::isnan(c.wavelength_min)) c.wavelength_min = band_min;
  if (std::isnan(c.wavelength_max)) c.wavelength_max = band_max;
  RequireNumber(index, "wavelength_min", c.wavelength_min, true, "m");
  RequireNumber(index, "wavelength_max", c.wavelength_max, true, "m");
  if (!(c.wavelength_min < c.wavelength_max)) {
    std::ostringstream what;
    what << "the wavelength band " << c.wavelength_min << "-"
         << c.wavelength_max
         << " m is not valid: expected shortest < longest wavelength in m";
    FailComponent(index, what.str());
  }
  RequireNumber(index, "scale", c.scale, true, "(dimensionless)");
  if (c.harmonics < 1) {
    FailComponent(index,
                  "harmonics = " + std::to_string(c.harmonics) +
                      " is not valid: expected at least 1 term");
  }
  const double shortest = 2.0 * dx;
  double wavelength_min = c.wavelength_min;
  if (c.wavelength_max <= shortest) {
    if (notes != nullptr) {
      std::ostringstream note;
      note << ToString(c.spectrum) << ": the whole band " << c.wavelength_min
           << "-" << c.wavelength_max
           << " m is not longer than twice the grid spacing " << dx
           << " m; the component is left out";
      notes->push_back(note.str());
    }
    return;
  }
  if (wavelength_min < shortest) {
    if (notes != nullptr) {
      std::ostringstream note;
      note << ToString(c.spectrum) << ": wavelengths " << c.wavelength_min
           << "-" << shortest << " m are shorter than twice the grid spacing "
           << dx << " m and are left out";
      notes->push_back(note.str());
    }
    wavelength_min = shortest;
  }
  const std::vector<double> z = GenerateProfileAt(c.spectrum,
                                                  wavelength_min,
                                                  c.wavelength_max,
                                                  x_start,
                                                  dx,
                                                  n,
                                                  seed,
                                                  c.harmonics,
                                                  c.scale);
  for (std::size_t j = 0; j < n; ++j) (*values)[j] += z[j];
}

void AddHarmonic(const HarmonicComponent& c,
                 std::size_t index,
                 double x_start,
                 double dx,
                 std::size_t n,
                 std::vector<double>* values,
                 std::vector<std::string>* notes) {
  RequireNumber(index, "amplitude", c.amplitude, false, "m");
  RequireNumber(index, "wavelength", c.wavelength, true, "m");
  RequireNumber(index, "phase", c.phase, false, "rad");
  if (notes != nullptr && c.wavelength < 2.0 * dx) {
    std::ostringstream note;
    note << "harmonic: the wavelength " << c.wavelength
         << " m is shorter than twice the grid spacing " << dx
         << " m; it is sampled as given and aliases to a longer wavelength";
    notes->push_back(note.str());
  }
  const double kappa = 2.0 * kPi / c.wavelength;
  for (std::size_t j = 0; j < n; ++j) {
    (*values)[j] +=
        c.amplitude * std::cos(kappa * GridPosition(x_start, dx, j) + c.phase);
  }
}

void NoteNarrowDip(const char* what,
                   double length,
                   double dx,
                   std::vector<std::string>* notes) {
  if (notes == nullptr || !(length < 2.0 * dx)) return;
  std::ostringstream note;
  note << what << ": the length " << length
       << " m is shorter than twice the grid spacing " << dx
       << " m; the samples do not resolve its shape";
  notes->push_back(note.str());
}

void AddDip(const DipComponent& c,
            std::size_t index,
            double x_start,
            double dx,
            std::size_t n,
            std::vector<double>* values,
            std::vector<std::string>* notes) {
  RequireNumber(index, "x_center", c.x_center, false, "m");
  RequireNumber(index, "depth", c.depth, false, "m");
  RequireNumber(index, "length", c.length, true, "m");
  NoteNarrowDip("dip", c.length, dx, notes);
  for (std::size_t j = 0; j < n; ++j) {
    (*values)[j] +=
        CosineDip(GridPosition(x_start, dx, j) - c.x_center, c.depth, c.length);
  }
}

void AddJoints(const JointsComponent& c,
               std::size_t index,
               double x_start,
               double dx,
               std::size_t n,
               std::vector<double>* values,
               std::vector<std::string>* notes) {
  RequireNumber(index, "x_first", c.x_first, false, "m");
  RequireNumber(index, "spacing", c.spacing, true, "m");
  RequireNumber(index, "depth", c.depth, false, "m");
  RequireNumber(index, "length", c.length, true, "m");
  if (!(c.spacing > c.length)) {
    std::ostringstream what;
    what << "spacing = " << c.spacing
         << " m is not valid: expected a joint spacing greater than the dip "
            "length "
         << c.length << " m";
    FailComponent(index, what.str());
  }
  NoteNarrowDip("joints", c.length, dx, notes);
  for (std::size_t j = 0; j < n; ++j) {
    const double x = GridPosition(x_start, dx, j);
    // Only the nearest joint can reach x, since spacing > length.
    const double nearest = std::round((x - c.x_first) / c.spacing);
    const double d = x - (c.x_first + nearest * c.spacing);
    (*values)[j] += CosineDip(d, c.depth, c.length);
  }
}

void AddProfile(const ProfileComponent& c,
                double x_start,
                double dx,
                std::size_t n,
                std::vector<double>* values) {
  const std::size_t m = c.x.size();
  if (m < 2 || c.r.size() != m) {
    throw InputError(c.file,
                     "",
                     "the measured profile has " + std::to_string(m) +
                         " positions and " + std::to_string(c.r.size()) +
                         " values: expected equal numbers, at least 2");
  }
  for (std::size_t i = 0; i < m; ++i) {
    if (!std::isfinite(c.x[i]) || !std::isfinite(c.r[i]) ||
        (i > 0 && !(c.x[i] > c.x[i - 1]))) {
      throw InputError(c.file,
                       "point " + std::to_string(i + 1),
                       "the measured profile's positions x [m] must be finite "
                       "and strictly increasing, with finite values r [m]");
    }
  }
  if (n == 0) return;
  const double grid_first = x_start;
  const double grid_last = GridPosition(x_start, dx, n - 1);
  const double slack =
      kCoverageSlack *
      std::max({1.0, std::abs(grid_first), std::abs(grid_last)});
  const double short_start = c.x.front() - grid_first;
  const double short_end = grid_last - c.x.back();
  if (short_start > slack || short_end > slack) {
    std::ostringstream what;
    what.precision(10);
    what << "the measured profile covers x = " << c.x.front() << " .. "
         << c.x.back() << " m but the sample grid needs x = " << grid_first
         << " .. " << grid_last << " m: it is ";
    if (short_start > slack) {
      what << short_start << " m short at the start";
      if (short_end > slack) what << " and ";
    }
    if (short_end > slack) what << short_end << " m short at the end";
    what << "; extend the profile or shorten the record";
    throw InputError(c.file, "", what.str());
  }
  std::size_t i = 0;  // segment [x[i], x[i + 1]]
  for (std::size_t j = 0; j < n; ++j) {
    const double x = GridPosition(x_start, dx, j);
    while (i + 2 < m && c.x[i + 1] <= x) ++i;
    const double t = std::clamp((x - c.x[i]) / (c.x[i + 1] - c.x[i]), 0.0, 1.0);
    double r = c.r[i];
    if (t == 1.0) {
      r = c.r[i + 1];
    } else if (t > 0.0) {
      r += t * (c.r[i + 1] - c.r[i]);
    }
    (*values)[j] += r;
  }
}

}  // namespace

SampledProfile SampleIrregularity(const IrregularitySpec& spec,
                                  double x_start,
                                  double dx,
                                  std::size_t n,
                                  std::vector<std::string>* notes) {
  if (!std::isfinite(x_start)) {
    std::ostringstream what;
    what << "x_start = " << x_start << " is not valid: expected a finite "
         << "number in m";
    throw InputError("", "x_start", what.str());
  }
  if (!(std::isfinite(dx) && dx > 0.0)) {
    std::ostringstream what;
    what << "dx = " << dx << " is not valid: expected a positive grid spacing "
         << "in m";
    throw InputError("", "dx", what.str());
  }
  if (n > 0 && !std::isfinite(GridPosition(x_start, dx, n - 1))) {
    throw InputError("",
                     "dx",
                     "the grid end x_start + (n - 1) dx is not finite: "
                     "expected a grid of finite positions in m");
  }
  SampledProfile profile;
  profile.x_start = x_start;
  profile.dx = dx;
  profile.values.assign(n, 0.0);
  std::vector<double>* values = &profile.values;
  uint64_t random_index = 0;
  for (std::size_t index = 0; index < spec.components.size(); ++index) {
    const IrregularityComponent& component = spec.components[index];
    if (const auto* c = std::get_if<SpectrumComponent>(&component)) {
      AddSpectrum(
          *c, index, spec.seed + random_index, x_start, dx, n, values, notes);
      ++random_index;  // counted even when the band is dropped
    } else if (const auto* h = std::get_if<HarmonicComponent>(&component)) {
      AddHarmonic(*h, index, x_start, dx, n, values, notes);
    } else if (const auto* d = std::get_if<DipComponent>(&component)) {
      AddDip(*d, index, x_start, dx, n, values, notes);
    } else if (const auto* jc = std::get_if<JointsComponent>(&component)) {
      AddJoints(*jc, index, x_start, dx, n, values, notes);
    } else {
      AddProfile(std::get<ProfileComponent>(component), x_start, dx, n, values);
    }
  }
  return profile;
}

}  // namespace railid
