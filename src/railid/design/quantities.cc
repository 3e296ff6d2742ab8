// SPDX-License-Identifier: MIT
// Spectrum-based, stability and static quantities; the forced-response ones
// are in forced_quantities.cc.
#include "railid/design/quantities.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "railid/coupled/static_solution.h"
#include "railid/spectrum/stability.h"

namespace railid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string AtSpeed(double v) {
  std::ostringstream s;
  s << "v = " << v << " m/s";
  return s.str();
}

// The spectrum of p at v from `spectra` when it covers the band, else new.
Spectrum SpectrumAt(const Parameters<double>& p,
                    double v,
                    double fmax_hz,
                    const SpectrumSet* spectra) {
  if (spectra != nullptr && spectra->fmax_hz >= fmax_hz) {
    for (std::size_t i = 0; i < spectra->speeds.size(); ++i) {
      if (spectra->speeds[i] == v) return spectra->spectra[i];
    }
  }
  Parameters<double> at = p;
  at.v = v;
  SpectrumOptions options;
  options.fmax_hz = fmax_hz;
  return ComputeSpectrum(at, options);
}

// Least damping ratio or the named mode's frequency from one spectrum.
bool SpectrumValue(const QuantitySpec& spec,
                   const Spectrum& s,
                   double* value,
                   std::string* why) {
  if (!s.certified) {
    *why = "spectrum not certified (" + s.message + ")";
    return false;
  }
  *value = kNaN;
  for (const CoupledMode& m : s.modes) {
    if (m.frequency_hz < spec.band_hz[0] || m.frequency_hz > spec.band_hz[1])
      continue;
    if (spec.kind == QuantityKind::kMinDampingRatio) {
      if (!(*value <= m.damping_ratio)) *value = m.damping_ratio;
    } else if (m.name == spec.mode_name) {
      *value = m.frequency_hz;  // modes are sorted by frequency: the lowest
      return true;
    }
  }
  if (std::isnan(*value)) {
    *why = spec.kind == QuantityKind::kMinDampingRatio
               ? "no mode in the band"
               : "no " + spec.mode_name + " mode in the band";
    return false;
  }
  return true;
}

// Largest static compression of the chosen springs (statically determinate
// loads; SolveStaticDirect, coupled/static_solution.h).
double StaticDeflection(const QuantitySpec& spec, const Parameters<double>& p) {
  const StaticSolution<double> st = SolveStaticDirect(p);
  const auto& z = st.body_points;
  const auto& Z = st.wheelset_displacement;
  double out = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < 2; ++j) {
    // Eqs. (3)-(5): primary compression z_i - Z_i, secondary z_{5+j} minus
    // the mean of the bogie's two primary points.
    const double primary[2] = {z[2 * j] - Z[2 * j],
                               z[2 * j + 1] - Z[2 * j + 1]};
    const double secondary = z[4 + j] - (z[2 * j] + z[2 * j + 1]) / 2.0;
    switch (spec.stage) {
      case SuspensionStage::kPrimary:
        out = std::max({out, primary[0], primary[1]});
        break;
      case SuspensionStage::kSecondary:
        out = std::max(out, secondary);
        break;
      case SuspensionStage::kTotal:
        out = std::max(out, z[4 + j] - (Z[2 * j] + Z[2 * j + 1]) / 2.0);
        break;
    }
  }
  return out;
}

void Aggregate(const QuantitySpec& spec, QuantityValue* q) {
  if (!q->ok) return;
  switch (spec.kind) {
    case QuantityKind::kMinDampingRatio:
      q->value = *std::min_element(q->values.begin(), q->values.end());
      break;
    case QuantityKind::kWheelForceRms:
    case QuantityKind::kWheelForceMaxRms:
    case QuantityKind::kCarbodyAccelerationRms:
      q->value = *std::max_element(q->values.begin(), q->values.end());
      break;
    default:
      q->value = q->values.front();
      break;
  }
}

}  // namespace

SpectrumSet ComputeSpectra(const Parameters<double>& p,
                           const std::vector<double>& speeds,
                           double fmax_hz) {
  SpectrumSet set;
  set.fmax_hz = fmax_hz;
  for (double v : speeds) {
    set.speeds.push_back(v);
    set.spectra.push_back(SpectrumAt(p, v, fmax_hz, nullptr));
  }
  return set;
}

std::vector<double> QuantitySpeeds(const QuantitySpec& spec,
                                   const std::vector<double>& study_speeds) {
  if (spec.speed) return {*spec.speed};
  return study_speeds;
}

bool UsesSpectrum(const QuantitySpec& spec) {
  return spec.kind == QuantityKind::kMinDampingRatio ||
         spec.kind == QuantityKind::kModalFrequency;
}

QuantityValue EvaluateQuantity(const QuantitySpec& spec,
                               const Parameters<double>& p,
                               const std::vector<double>& study_speeds,
                               const SpectrumSet* spectra) {
  QuantityValue q;
  q.name = QuantityName(spec);
  if (spec.kind == QuantityKind::kCriticalSpeed) {
    StabilityOptions options;
    options.v_min = spec.v_min;
    options.v_max = spec.v_max;
    options.steps = spec.steps;
    options.spectrum.fmax_hz = spec.band_hz[1];
    const StabilityResult r = ComputeStability(p, options);
    if (!r.all_certified) {
      q.message = "a spectrum of the speed grid is not certified";
      return q;
    }
    q.value = r.critical_speed ? *r.critical_speed
                               : std::numeric_limits<double>::infinity();
    q.values = {q.value};
    q.ok = true;
    return q;
  }
  if (spec.kind == QuantityKind::kStaticSuspensionDeflection) {
    q.value = StaticDeflection(spec, p);
    q.values = {q.value};
    q.ok = std::isfinite(q.value);
    if (!q.ok) q.message = "static solution not finite";
    return q;
  }
  q.speeds = QuantitySpeeds(spec, study_speeds);
  for (double v : q.speeds) {
    double value = kNaN;
    std::string why;
    bool ok = false;
    Parameters<double> at = p;
    at.v = v;
    if (UsesSpectrum(spec)) {
      ok = SpectrumValue(
          spec, SpectrumAt(p, v, spec.band_hz[1], spectra), &value, &why);
    } else if (spec.kind == QuantityKind::kCarbodyAccelerationRms) {
      std::array<double, 3> var{};
      ok = CarbodyAccelerationVariances(spec, at, &var, &why);
      if (ok) {
        const int pick = static_cast<int>(spec.position);
        value = pick < 3 ? std::sqrt(var[pick])
                         : std::sqrt(*std::max_element(var.begin(), var.end()));
      }
    } else {
      std::array<double, 4> var{};
      ok = WheelForceVariances(spec, at, &var, &why);
      if (ok && spec.kind == QuantityKind::kWheelForceRms) {
        value = std::sqrt((var[0] + var[1] + var[2] + var[3]) / 4.0);
      } else if (ok) {
        value = std::sqrt(*std::max_element(var.begin(), var.end()));
      }
    }
    q.values.push_back(value);
    if (!ok) {
      q.message = why + " at " + AtSpeed(v);
      return q;
    }
  }
  q.ok = true;
  Aggregate(spec, &q);
  return q;
}

}  // namespace railid
