// SPDX-License-Identifier: MIT
// Spectrum-based, stability and static quantities; the forced-response ones
// are in forced_quantities.cc.
#include "railid/design/quantities.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "railid/core/check.h"
#include "railid/coupled/static_solution.h"
#include "railid/design/quantity_functions.h"
#include "railid/design/quantity_table.h"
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

// Whether the spectrum can be trusted; *why when not.
bool Certified(const Spectrum& s, std::string* why) {
  if (!s.certified) *why = "spectrum not certified (" + s.message + ")";
  return s.certified;
}

bool InBand(const QuantitySpec& spec, const CoupledMode& m) {
  return m.frequency_hz >= spec.band_hz[0] && m.frequency_hz <= spec.band_hz[1];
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

void Aggregate(QuantityAggregate aggregate, QuantityValue* q) {
  switch (aggregate) {
    case QuantityAggregate::kMin:
      q->value = *std::min_element(q->values.begin(), q->values.end());
      break;
    case QuantityAggregate::kMax:
      q->value = *std::max_element(q->values.begin(), q->values.end());
      break;
    case QuantityAggregate::kFirst:
      q->value = q->values.front();
      break;
  }
}

// A speed-independent quantity: one evaluation of p as it is.
QuantityValue EvaluateOnce(const QuantitySpec& spec,
                           const Parameters<double>& p,
                           const SpectrumSet* spectra,
                           QuantityValue q) {
  double value = kNaN;
  std::string why;
  q.ok = EvaluationFunction(spec.kind)({spec, p, spectra}, &value, &why);
  q.value = value;
  q.values = {value};
  if (!q.ok) q.message = why;
  return q;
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
  return QuantityInfoOf(spec).evaluation == QuantityEvaluation::kSpectrum;
}

QuantityFunction EvaluationFunction(QuantityKind kind) {
  // One row per QuantityKind (quantity_table.h).
  static const std::pair<QuantityKind, QuantityFunction> kFunctions[] = {
      {QuantityKind::kMinDampingRatio, &MinDampingRatioAt},
      {QuantityKind::kCriticalSpeed, &CriticalSpeedOf},
      {QuantityKind::kWheelForceRms, &WheelForceRmsAt},
      {QuantityKind::kWheelForceMaxRms, &WheelForceRmsAt},
      {QuantityKind::kCarbodyAccelerationRms, &CarbodyAccelerationRmsAt},
      {QuantityKind::kModalFrequency, &ModalFrequencyAt},
      {QuantityKind::kStaticSuspensionDeflection,
       &StaticSuspensionDeflectionOf},
  };
  for (const auto& [k, function] : kFunctions) {
    if (k == kind) return function;
  }
  RAILID_CHECK(
      false,
      "no evaluation function for quantity kind " << static_cast<int>(kind));
  return nullptr;
}

bool MinDampingRatioAt(const QuantityAt& at, double* value, std::string* why) {
  const Spectrum s = SpectrumAt(at.p, at.p.v, at.spec.band_hz[1], at.spectra);
  if (!Certified(s, why)) return false;
  *value = kNaN;
  for (const CoupledMode& m : s.modes) {
    if (InBand(at.spec, m) && !(*value <= m.damping_ratio))
      *value = m.damping_ratio;
  }
  if (std::isnan(*value)) *why = "no mode in the band";
  return !std::isnan(*value);
}

bool ModalFrequencyAt(const QuantityAt& at, double* value, std::string* why) {
  const Spectrum s = SpectrumAt(at.p, at.p.v, at.spec.band_hz[1], at.spectra);
  if (!Certified(s, why)) return false;
  for (const CoupledMode& m : s.modes) {
    if (InBand(at.spec, m) && m.name == at.spec.mode_name) {
      *value = m.frequency_hz;  // modes are sorted by frequency: the lowest
      return true;
    }
  }
  *why = "no " + at.spec.mode_name + " mode in the band";
  return false;
}

bool CriticalSpeedOf(const QuantityAt& at, double* value, std::string* why) {
  StabilityOptions options;
  options.v_min = at.spec.v_min;
  options.v_max = at.spec.v_max;
  options.steps = at.spec.steps;
  options.spectrum.fmax_hz = at.spec.band_hz[1];
  const StabilityResult r = ComputeStability(at.p, options);
  if (!r.all_certified) {
    *why = "a spectrum of the speed grid is not certified";
    return false;
  }
  *value = r.critical_speed ? *r.critical_speed
                            : std::numeric_limits<double>::infinity();
  return true;
}

bool StaticSuspensionDeflectionOf(const QuantityAt& at,
                                  double* value,
                                  std::string* why) {
  *value = StaticDeflection(at.spec, at.p);
  if (!std::isfinite(*value)) *why = "static solution not finite";
  return std::isfinite(*value);
}

QuantityValue EvaluateQuantity(const QuantitySpec& spec,
                               const Parameters<double>& p,
                               const std::vector<double>& study_speeds,
                               const SpectrumSet* spectra) {
  const QuantityInfo& info = QuantityInfoOf(spec);
  QuantityValue q;
  q.name = QuantityName(spec);
  if (!SpeedDependent(info.evaluation))
    return EvaluateOnce(spec, p, spectra, std::move(q));
  const QuantityFunction evaluate = EvaluationFunction(spec.kind);
  q.speeds = QuantitySpeeds(spec, study_speeds);
  for (double v : q.speeds) {
    Parameters<double> at = p;
    at.v = v;
    double value = kNaN;
    std::string why;
    const bool ok = evaluate({spec, at, spectra}, &value, &why);
    q.values.push_back(value);
    if (!ok) {
      q.message = why + " at " + AtSpeed(v);
      return q;
    }
  }
  q.ok = true;
  Aggregate(info.aggregate, &q);
  return q;
}

}  // namespace railid
