// SPDX-License-Identifier: MIT
#include "railid/design/quantity_table.h"

#include "railid/core/check.h"

namespace railid {
namespace {

using E = QuantityEvaluation;
using A = QuantityAggregate;
using O = QuantityOption;

// The options of the quantities read from the spectrum and of the forced
// ones (the order of ReadObjectKeys' "allowed keys" message).
const std::vector<O> kSpectrumOptions = {O::kBand, O::kSpeed};
const std::vector<O> kForcedOptions = {
    O::kBand, O::kSpeed, O::kIrregularity, O::kPoints};

QuantityInfo Modal(const char* name, const char* mode) {
  return {name,
          QuantityKind::kModalFrequency,
          mode,
          "Hz",
          "Im w / 2 pi of the lowest mode of the name in the band",
          E::kSpectrum,
          A::kFirst,
          kSpectrumOptions};
}

std::vector<QuantityInfo> MakeTable() {
  std::vector<O> carbody = kForcedOptions;
  carbody.push_back(O::kPosition);
  carbody.push_back(O::kWeighting);
  return {
      {"min_damping_ratio",
       QuantityKind::kMinDampingRatio,
       "",
       "-",
       "least damping ratio of the modes in the band over the speeds",
       E::kSpectrum,
       A::kMin,
       kSpectrumOptions},
      {"critical_speed",
       QuantityKind::kCriticalSpeed,
       "",
       "m/s",
       "first speed of the range where max Re w reaches 0",
       E::kSpeedScan,
       A::kFirst,
       {O::kSpeedRange, O::kSteps, O::kBand}},
      {"wheel_force_rms",
       QuantityKind::kWheelForceRms,
       "",
       "N",
       "sqrt of the mean over the wheels of the force variance",
       E::kForcedResponse,
       A::kMax,
       kForcedOptions},
      {"wheel_force_max_rms",
       QuantityKind::kWheelForceMaxRms,
       "",
       "N",
       "largest wheel-force rms of the four wheels",
       E::kForcedResponse,
       A::kMax,
       kForcedOptions},
      {"carbody_acceleration_rms",
       QuantityKind::kCarbodyAccelerationRms,
       "",
       "m/s^2",
       "carbody acceleration rms at a position, optionally Wb weighted",
       E::kForcedResponse,
       A::kMax,
       carbody},
      {"static_suspension_deflection",
       QuantityKind::kStaticSuspensionDeflection,
       "",
       "m",
       "largest static compression of the chosen suspension stage",
       E::kStatics,
       A::kFirst,
       {O::kStage}},
      // The mode names of spectrum.h.
      Modal("carbody_bounce_hz", "carbody_bounce"),
      Modal("carbody_pitch_hz", "carbody_pitch"),
      Modal("bogie_bounce_hz", "bogie_bounce"),
      Modal("bogie_pitch_hz", "bogie_pitch"),
      Modal("wheelset_bounce_hz", "wheelset_bounce"),
  };
}

}  // namespace

const std::vector<QuantityInfo>& QuantityTable() {
  static const std::vector<QuantityInfo> table = MakeTable();
  return table;
}

const QuantityInfo* FindQuantity(const std::string& name) {
  for (const QuantityInfo& info : QuantityTable()) {
    if (name == info.name) return &info;
  }
  return nullptr;
}

const QuantityInfo& QuantityInfoOf(const QuantitySpec& spec) {
  const QuantityInfo* first = nullptr;
  for (const QuantityInfo& info : QuantityTable()) {
    if (info.kind != spec.kind) continue;
    if (spec.kind != QuantityKind::kModalFrequency ||
        spec.mode_name == info.mode_name)
      return info;
    if (first == nullptr) first = &info;
  }
  RAILID_CHECK(first != nullptr, "every QuantityKind has a row");
  return *first;
}

bool SpeedDependent(QuantityEvaluation evaluation) {
  return evaluation == QuantityEvaluation::kSpectrum ||
         evaluation == QuantityEvaluation::kForcedResponse;
}

}  // namespace railid
