// SPDX-License-Identifier: MIT
#include "railid/params/parameters.h"

#include "railid/core/names.h"
#include "railid/core/error.h"

namespace railid {

const std::array<ParameterInfo, kNumParameters>& ParameterTable() {
  using C = ParameterInfo::Constraint;
  constexpr C kPos = ParameterInfo::kPositive;
  constexpr C kNonNeg = ParameterInfo::kNonNegative;
  constexpr C kAny = ParameterInfo::kAny;
  static const std::array<ParameterInfo, kNumParameters> table = {{
      {"rho", "track", "kg/m^3", "rail density", kPos},
      {"A", "track", "m^2", "cross-section area of the two rails", kPos},
      {"I", "track", "m^4", "second moment of area of the two rails", kPos},
      {"E", "track", "Pa", "Young's modulus of the rail", kPos},
      {"s", "track", "N/m^2", "foundation stiffness (both rails)", kPos},
      {"k", "track", "N s/m^2", "foundation damping (both rails)", kNonNeg},
      {"l1", "vehicle", "m", "bogie 1 arm to wheelset 1 (front)", kPos},
      {"l2", "vehicle", "m", "bogie 1 arm to wheelset 2 (rear)", kPos},
      {"l3", "vehicle", "m", "bogie 2 arm to wheelset 3 (front)", kPos},
      {"l4", "vehicle", "m", "bogie 2 arm to wheelset 4 (rear)", kPos},
      {"l5", "vehicle", "m", "carbody arm to bogie 1 (front)", kPos},
      {"l6", "vehicle", "m", "carbody arm to bogie 2 (rear)", kPos},
      {"h1", "vehicle", "m", "air-drag lever above bogie 1 mass centre", kAny},
      {"h2", "vehicle", "m", "air-drag lever above bogie 2 mass centre", kAny},
      {"h3", "vehicle", "m", "air-drag lever above carbody mass centre", kAny},
      {"m1", "vehicle", "kg", "wheelset 1 mass", kPos},
      {"m2", "vehicle", "kg", "wheelset 2 mass", kPos},
      {"m3", "vehicle", "kg", "wheelset 3 mass", kPos},
      {"m4", "vehicle", "kg", "wheelset 4 mass", kPos},
      {"M1", "vehicle", "kg", "bogie 1 mass", kPos},
      {"M2", "vehicle", "kg", "bogie 2 mass", kPos},
      {"M3", "vehicle", "kg", "carbody mass", kPos},
      {"Theta1", "vehicle", "kg m^2", "bogie 1 pitch inertia", kPos},
      {"Theta2", "vehicle", "kg m^2", "bogie 2 pitch inertia", kPos},
      {"Theta3", "vehicle", "kg m^2", "carbody pitch inertia", kPos},
      {"s1", "vehicle", "N/m", "primary stiffness, wheelset 1", kPos},
      {"s2", "vehicle", "N/m", "primary stiffness, wheelset 2", kPos},
      {"s3", "vehicle", "N/m", "primary stiffness, wheelset 3", kPos},
      {"s4", "vehicle", "N/m", "primary stiffness, wheelset 4", kPos},
      {"s5", "vehicle", "N/m", "secondary stiffness, bogie 1", kPos},
      {"s6", "vehicle", "N/m", "secondary stiffness, bogie 2", kPos},
      {"k1", "vehicle", "N s/m", "primary damping, wheelset 1", kNonNeg},
      {"k2", "vehicle", "N s/m", "primary damping, wheelset 2", kNonNeg},
      {"k3", "vehicle", "N s/m", "primary damping, wheelset 3", kNonNeg},
      {"k4", "vehicle", "N s/m", "primary damping, wheelset 4", kNonNeg},
      {"k5", "vehicle", "N s/m", "secondary damping, bogie 1", kNonNeg},
      {"k6", "vehicle", "N s/m", "secondary damping, bogie 2", kNonNeg},
      {"a1", "vehicle", "N s^2/m^2", "air-drag coefficient, bogie 1", kNonNeg},
      {"a2", "vehicle", "N s^2/m^2", "air-drag coefficient, bogie 2", kNonNeg},
      {"a3", "vehicle", "N s^2/m^2", "air-drag coefficient, carbody", kNonNeg},
      {"sH", "contact", "N/m", "linearised Hertz stiffness per wheelset", kPos},
      {"kH", "contact", "N s/m", "contact damping per wheelset", kNonNeg},
      {"v", "", "m/s", "vehicle speed", kNonNeg},
  }};
  return table;
}

int ParameterIndex(const std::string& name) {
  const auto& table = ParameterTable();
  for (int i = 0; i < kNumParameters; ++i) {
    if (name == table[i].name) return i;
  }
  return -1;
}

std::string ParameterNameHint(const std::string& name,
                              const std::vector<std::string>& extra) {
  std::vector<std::string> names = extra;
  for (const ParameterInfo& info : ParameterTable()) names.push_back(info.name);
  const std::string hint = SuggestName(name, names);
  return hint.empty() ? "" : " (did you mean " + hint + "?)";
}

const char* FoundationModelName(FoundationModel model) {
  switch (model) {
    case FoundationModel::kWinkler:
      return "winkler";
    case FoundationModel::kTwoLayer:
      return "two_layer";
    case FoundationModel::kThreeLayer:
      return "three_layer";
  }
  return "winkler";
}

const std::array<FoundationParameterInfo, kNumFoundationParameters>&
FoundationParameterTable() {
  static const std::array<FoundationParameterInfo, kNumFoundationParameters>
      table = {{
          {"s_pad", "N/m^2", "rail-pad stiffness (both rails)", true, 1},
          {"k_pad", "N s/m^2", "rail-pad damping (both rails)", false, 1},
          {"m_sleeper", "kg/m", "sleeper mass per metre of track", true, 1},
          {"s_ballast", "N/m^2", "ballast stiffness (both rails)", true, 1},
          {"k_ballast", "N s/m^2", "ballast damping (both rails)", false, 1},
          {"m_ballast", "kg/m", "ballast mass per metre of track", true, 2},
          {"s_subgrade", "N/m^2", "subgrade stiffness (both rails)", true, 2},
          {"k_subgrade", "N s/m^2", "subgrade damping (both rails)", false, 2},
      }};
  return table;
}

int ExtendedParameterIndex(const std::string& name) {
  const int paper = ParameterIndex(name);
  if (paper >= 0) return paper;
  const auto& table = FoundationParameterTable();
  for (int i = 0; i < kNumFoundationParameters; ++i) {
    if (name == table[i].name) return kNumParameters + i;
  }
  return -1;
}

const char* ExtendedParameterName(int index) {
  if (index < kNumParameters) return ParameterTable()[index].name;
  return FoundationParameterTable()[index - kNumParameters].name;
}

void RequireWinklerFoundation(const TrackParameters<double>& track,
                              const std::string& engine,
                              const std::string& file,
                              const std::string& pointer) {
  if (track.foundation == FoundationModel::kWinkler) return;
  throw InputError(file,
                   pointer + "/track/foundation/model",
                   std::string("track.foundation.model = ") +
                       FoundationModelName(track.foundation) + ": the " +
                       engine +
                       " engine supports only winkler so far (issue 17)");
}

}  // namespace railid
