// SPDX-License-Identifier: MIT
#include "railid/io/params_json.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/core/format.h"

namespace railid {
namespace {

using nlohmann::json;

constexpr double kDefaultGravity = 9.81;  // [m/s^2]

struct Group {
  const char* key;
  const char* what;  // names the object in messages
};
constexpr Group kGroups[] = {
    {"track", "the track parameters"},
    {"vehicle", "the vehicle parameters"},
    {"contact", "the wheel-rail contact parameters"},
};

const NumberSpec& GravitySpec() {
  static const NumberSpec spec{
      "gravitational acceleration", "m/s^2", NumberSign::kPositive};
  return spec;
}

NumberSpec SpecOf(const ParameterInfo& info) {
  NumberSign sign = NumberSign::kAny;
  if (info.constraint == ParameterInfo::kPositive) sign = NumberSign::kPositive;
  if (info.constraint == ParameterInfo::kNonNegative) {
    sign = NumberSign::kNonNegative;
  }
  return NumberSpec{info.description, info.unit, sign};
}

std::string PointerOf(const ParameterInfo& info) {
  const std::string group = info.group;
  return group.empty() ? AppendPointer("", info.name)
                       : AppendPointer(AppendPointer("", group), info.name);
}

std::string Hint(const ParameterInfo& info) {
  return std::string(info.description) + ", " + info.unit;
}

NumberSpec SpecOf(const FoundationParameterInfo& info) {
  return NumberSpec{
      info.description,
      info.unit,
      info.positive ? NumberSign::kPositive : NumberSign::kNonNegative};
}

constexpr FoundationModel kFoundationModels[] = {FoundationModel::kWinkler,
                                                 FoundationModel::kTwoLayer,
                                                 FoundationModel::kThreeLayer};

// The keys of /track/foundation for `model`: "model" and its layer values.
std::vector<KeySpec> FoundationKeys(FoundationModel model) {
  std::vector<KeySpec> keys{
      KeySpec{"model", true, "\"winkler\", \"two_layer\" or \"three_layer\""}};
  const auto& table = FoundationParameterTable();
  for (int i = 0; i < kNumFoundationParameters; ++i) {
    if (!FoundationUses(model, i)) continue;
    keys.push_back(
        KeySpec{table[i].name,
                true,
                std::string(table[i].description) + ", " + table[i].unit});
  }
  return keys;
}

// The foundation model of the track object `track` (kWinkler when it has no
// "foundation"). Validates the structure of /track/foundation.
FoundationModel ReadFoundationModel(const json& track, const JsonPath& at) {
  if (!track.is_object() || !track.contains("foundation")) {
    return FoundationModel::kWinkler;
  }
  const json& f = track.at("foundation");
  const JsonPath f_at = at.Child("foundation");
  if (!f.is_object()) {
    ReadObjectKeys(f,
                   f_at,
                   "the track foundation",
                   FoundationKeys(FoundationModel::kWinkler));
  }
  if (!f.contains("model")) {
    f_at.Fail(
        "the track foundation has no \"model\": expected \"winkler\", "
        "\"two_layer\" or \"three_layer\" (docs/parameters.md)");
  }
  const json& name = f.at("model");
  const std::string text = name.is_string() ? name.get<std::string>() : "";
  for (FoundationModel model : kFoundationModels) {
    if (text != FoundationModelName(model)) continue;
    // A layer value of a richer model is named as such, not just "unknown".
    const auto& table = FoundationParameterTable();
    for (int i = 0; i < kNumFoundationParameters; ++i) {
      if (f.contains(table[i].name) && !FoundationUses(model, i)) {
        f_at.Child(table[i].name)
            .Fail(std::string(table[i].name) + " (" + table[i].description +
                  ") is a layer of the " +
                  (table[i].min_mass_layers == 1 ? "two_layer and three_layer "
                                                   "models"
                                                 : "three_layer model") +
                  ", not of " + text + ": remove it or change \"model\"");
      }
    }
    ReadObjectKeys(f, f_at, "the track foundation", FoundationKeys(model));
    return model;
  }
  f_at.Child("model").Fail(
      DescribeJsonValue(name) +
      ": expected \"winkler\" (one damped layer s, k: the paper's model), "
      "\"two_layer\" (pad, sleeper mass, ballast) or \"three_layer\" (pad, "
      "sleeper mass, ballast, ballast mass, subgrade)");
}

// The keys of /track: the paper's, with s and k only for the Winkler model.
std::vector<KeySpec> TrackKeys(FoundationModel model) {
  std::vector<KeySpec> keys;
  for (const ParameterInfo& info : ParameterTable()) {
    if (std::string("track") != info.group) continue;
    const std::string name = info.name;
    const bool winkler_only = name == "s" || name == "k";
    keys.push_back(KeySpec{
        name, !winkler_only || model == FoundationModel::kWinkler, Hint(info)});
  }
  keys.push_back(KeySpec{"foundation",
                         false,
                         "the foundation model and its layers (default "
                         "{\"model\": \"winkler\"}: s and k)"});
  return keys;
}

// A layered foundation replaces s and k; either one given is refused.
void RefuseWinklerValues(const json& track,
                         const JsonPath& at,
                         FoundationModel model) {
  if (model == FoundationModel::kWinkler) return;
  for (const char* key : {"s", "k"}) {
    if (!track.contains(key)) continue;
    at.Child(key).Fail(
        std::string(key) + " is the single Winkler layer's " +
        (key[0] == 's' ? "stiffness" : "damping") +
        ", but track.foundation.model = " + FoundationModelName(model) +
        " describes the foundation by its layers (s_pad, k_pad, m_sleeper, "
        "s_ballast, k_ballast, ...): remove " +
        key +
        " (a value here would "
        "be silently ignored or contradict the layers)");
  }
}

// The keys of one group ("" = the top-level parameters, i.e. v) in paper order.
std::vector<KeySpec> GroupKeys(const std::string& group) {
  std::vector<KeySpec> keys;
  for (const ParameterInfo& info : ParameterTable()) {
    if (group == info.group)
      keys.push_back(KeySpec{info.name, true, Hint(info)});
  }
  return keys;
}

std::vector<KeySpec> TopLevelKeys() {
  std::vector<KeySpec> keys;
  for (const Group& group : kGroups) {
    std::string names;
    for (const KeySpec& key : GroupKeys(group.key)) {
      names += (names.empty() ? "" : ", ") + key.name;
    }
    keys.push_back(
        KeySpec{group.key, true, std::string(group.what) + ": " + names});
  }
  for (KeySpec& key : GroupKeys("")) keys.push_back(key);
  keys.push_back(KeySpec{"g", false, "gravitational acceleration, m/s^2"});
  return keys;
}

// Six significant digits: enough to see by how much a check failed, and free
// of the rounding noise of computed values (0.08000000000000007).
// `text` with every pointer in it (a '/' at the start or after a space)
// prefixed by `base`.
std::string Rebased(const std::string& text, const std::string& base) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '/' && (i == 0 || text[i - 1] == ' ')) out += base;
    out += text[i];
  }
  return out;
}

void CheckBogiesDoNotOverlap(const Parameters<double>& p,
                             const JsonPath& root) {
  const auto& l = p.vehicle.l;
  const double span = l[4] + l[5];
  const double half_wheelbases = (l[0] + l[1] + l[2] + l[3]) / 2.0;
  if (span > half_wheelbases) return;
  const DerivedQuantities<double> d = Derive(p);
  const JsonPath l5 = root.Child("vehicle").Child("l5");
  const JsonPath l6 = root.Child("vehicle").Child("l6");
  l5.Fail(
      "the bogies overlap: " + l5.pointer + " + " + l6.pointer + " = " +
      FormatNumber(span) +
      " m must be greater than (l1 + l2 + l3 + l4) / 2 = " +
      FormatNumber(half_wheelbases) +
      " m, so that wheelset 2 (contact offset L2 = " + FormatNumber(d.L[1]) +
      " m) stays ahead of wheelset 3 (L3 = " + FormatNumber(d.L[2]) + " m)");
}

// Each value may be valid on its own while a product the model needs is not
// representable (E = I = 1e300 gives EI = inf, 1e-300 gives 0): reject that
// here as bad input rather than let a solver invariant fail as "a bug".
void CheckDerivedQuantitiesRepresentable(const Parameters<double>& p,
                                         const JsonPath& root) {
  const DerivedQuantities<double> d = Derive(p);
  const struct {
    double value;
    const char* name;
    const char* unit;
    const char* pointer;  // reported location: the dominant input
    const char* inputs;
    bool may_be_zero;
  } derived_all[] = {
      {d.EI,
       "bending stiffness E I",
       "N m^2",
       "/track/E",
       "/track/E and /track/I",
       false},
      {d.rhoA,
       "mass per length rho A",
       "kg/m",
       "/track/rho",
       "/track/rho and /track/A",
       false},
      {d.beta,
       "wavenumber beta = (s / 4 E I)^(1/4)",
       "1/m",
       "/track/s",
       "/track/s, /track/E and /track/I",
       false},
      {d.v_cr,
       "critical speed v_cr",
       "m/s",
       "/track/s",
       "/track/s, /track/E, /track/I, /track/rho and /track/A",
       false},
      {d.static_track_stiffness,
       "static track stiffness 2 s / beta",
       "N/m",
       "/track/s",
       "/track/s, /track/E and /track/I",
       false},
      {d.total_weight,
       "total weight (m1 + ... + M3) g",
       "N",
       "/vehicle/M3",
       "the masses in /vehicle and /g",
       false},
      {d.total_weight / p.contact.sH,
       "static contact compression W / sH",
       "m",
       "/contact/sH",
       "/contact/sH and the masses in /vehicle",
       false},
      {d.rhoA * p.v * p.v,
       "moving-mass term rho A v^2",
       "N",
       "/v",
       "/v, /track/rho and /track/A",
       true},
      {p.track.k * p.v,
       "damping term k v",
       "N/m",
       "/v",
       "/v and /track/k",
       true},
  };
  const bool winkler = p.track.foundation == FoundationModel::kWinkler;
  for (const auto& q : derived_all) {
    // s and k exist only in the Winkler model (NaN otherwise).
    const std::string inputs = q.inputs;
    const bool uses_s_or_k = inputs.find("/track/s") != std::string::npos ||
                             inputs.find("/track/k") != std::string::npos;
    if (!winkler && uses_s_or_k) continue;
    if (std::isfinite(q.value) && (q.value > 0.0 || q.may_be_zero)) continue;
    JsonPath{root.file, root.pointer + q.pointer}.Fail(
        Rebased(q.inputs, root.pointer) + " give a " + q.name + " of " +
        FormatNumber(q.value) + " " + q.unit +
        " (beyond the range of double precision): expected a finite, " +
        (q.may_be_zero ? "non-negative " : "positive ") + q.name);
  }
}

// /track/foundation of a layered track (nothing for the Winkler default, so
// that its files keep their bytes).
void WriteFoundation(const TrackParameters<double>& track,
                     nlohmann::ordered_json* out) {
  if (track.foundation == FoundationModel::kWinkler) return;
  nlohmann::ordered_json f = nlohmann::ordered_json::object();
  f["model"] = FoundationModelName(track.foundation);
  const auto& table = FoundationParameterTable();
  ForEachFoundationParameter(track.layers, [&](int i, const double& x) {
    if (!FoundationUses(track.foundation, i)) return;
    RAILID_CHECK(std::isfinite(x), "layer " << table[i].name << " = " << x);
    f[table[i].name] = x;
  });
  (*out)["foundation"] = f;
}

// Parses the finite number of "name=text" for `option`; `unit` words errors.
double OverrideValue(const std::string& assignment,
                     const std::string& unit,
                     const std::string& option) {
  const std::size_t eq = assignment.find('=');
  const std::string text = assignment.substr(eq + 1);
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(value)) {
    throw InputError("",
                     option,
                     "\"" + assignment + "\": expected a finite number in " +
                         unit + " for " + assignment.substr(0, eq));
  }
  return value;
}

// `j` with the foundation layer value `extended` (43..50) set from
// `assignment`; the layer must belong to p's foundation model.
nlohmann::ordered_json WithLayerOverride(const Parameters<double>& p,
                                         nlohmann::ordered_json j,
                                         const std::string& assignment,
                                         int extended,
                                         const std::string& option) {
  const int layer = extended - kNumParameters;
  const FoundationParameterInfo& info = FoundationParameterTable()[layer];
  if (!FoundationUses(p.track.foundation, layer)) {
    throw InputError("",
                     option,
                     "\"" + assignment + "\": " + info.name + " (" +
                         info.description +
                         ") is not a layer of track.foundation.model = " +
                         FoundationModelName(p.track.foundation));
  }
  j["track"]["foundation"][info.name] =
      OverrideValue(assignment, info.unit, option);
  return j;
}

}  // namespace

std::optional<NumberSpec> ParameterSpecAt(const std::string& pointer) {
  for (const ParameterInfo& info : ParameterTable()) {
    if (pointer == PointerOf(info)) return SpecOf(info);
  }
  for (const FoundationParameterInfo& info : FoundationParameterTable()) {
    if (pointer == std::string("/track/foundation/") + info.name) {
      return SpecOf(info);
    }
  }
  if (pointer == "/g") return GravitySpec();
  return std::nullopt;
}

Parameters<double> LoadParametersFile(const std::string& path) {
  return ParametersFromText(ReadTextFile(path), path);
}

Parameters<double> ParametersFromText(const std::string& text,
                                      const std::string& file) {
  return ParametersFromJson(ParseJsonText(text, file, &ParameterSpecAt), file);
}

Parameters<double> ParametersFromJson(const json& j, const std::string& file) {
  return ParametersFromJson(j, file, "");
}

Parameters<double> ParametersFromJson(const json& j,
                                      const std::string& file,
                                      const std::string& pointer) {
  const JsonPath root{file, pointer};
  // Structure first (all groups), so that a misspelt or misplaced key is
  // reported as such rather than as a missing value.
  ReadObjectKeys(j, root, "the parameter set", TopLevelKeys());
  const JsonPath track_at = root.Child("track");
  const FoundationModel model = ReadFoundationModel(j.at("track"), track_at);
  RefuseWinklerValues(j.at("track"), track_at, model);
  for (const Group& group : kGroups) {
    ReadObjectKeys(j.at(group.key),
                   root.Child(group.key),
                   group.what,
                   std::string(group.key) == "track" ? TrackKeys(model)
                                                     : GroupKeys(group.key));
  }
  Parameters<double> p;
  p.track.foundation = model;
  const auto& table = ParameterTable();
  ForEachParameter(p, [&](int i, double& x) {
    const ParameterInfo& info = table[i];
    const std::string group = info.group;
    if (group == "track" && !j.at("track").contains(info.name)) {
      x = std::numeric_limits<double>::quiet_NaN();  // s, k of a layered track
    } else if (group.empty()) {
      x = ReadNumberMember(j, info.name, root, SpecOf(info));
    } else {
      x = ReadNumberMember(
          j.at(group), info.name, root.Child(group), SpecOf(info));
    }
  });
  const auto& layer_table = FoundationParameterTable();
  ForEachFoundationParameter(p.track.layers, [&](int i, double& x) {
    if (!FoundationUses(model, i)) {
      x = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    x = ReadNumberMember(j.at("track").at("foundation"),
                         layer_table[i].name,
                         track_at.Child("foundation"),
                         SpecOf(layer_table[i]));
  });
  p.g = ReadOptionalNumberMember(j, "g", root, GravitySpec(), kDefaultGravity);
  CheckBogiesDoNotOverlap(p, root);
  CheckDerivedQuantitiesRepresentable(p, root);
  return p;
}

nlohmann::ordered_json ParametersToJson(const Parameters<double>& p) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  const auto& table = ParameterTable();
  const FoundationModel model = p.track.foundation;
  ForEachParameter(p, [&](int i, const double& x) {
    const ParameterInfo& info = table[i];
    const std::string group = info.group;
    const std::string name = info.name;
    if (model != FoundationModel::kWinkler && group == "track" &&
        (name == "s" || name == "k")) {
      return;  // replaced by the layers
    }
    RAILID_CHECK(std::isfinite(x), "parameter " << info.name << " = " << x);
    if (group.empty()) {
      out[info.name] = x;
    } else {
      out[group][info.name] = x;
    }
    if (name == "k" || (name == "E" && model != FoundationModel::kWinkler)) {
      WriteFoundation(p.track, &out["track"]);
    }
  });
  RAILID_CHECK(std::isfinite(p.g), "g = " << p.g);
  out["g"] = p.g;
  return out;
}

Parameters<double> ApplyParameterOverrides(
    const Parameters<double>& p,
    const std::vector<std::string>& assignments,
    const std::string& option) {
  nlohmann::ordered_json j = ParametersToJson(p);
  std::vector<std::string> layer_names;
  for (const auto& info : FoundationParameterTable()) {
    layer_names.push_back(info.name);
  }
  for (const std::string& assignment : assignments) {
    const std::size_t eq = assignment.find('=');
    const std::string name = assignment.substr(0, eq);
    const int extended = ExtendedParameterIndex(name);
    if (eq != std::string::npos && extended >= kNumParameters) {
      j = WithLayerOverride(p, j, assignment, extended, option);
      continue;
    }
    const int index = ParameterIndex(name);
    if (eq == std::string::npos || index < 0) {
      throw InputError("",
                       option,
                       "\"" + assignment +
                           "\": expected NAME=VALUE with NAME one of the 43 "
                           "paper parameters" +
                           ParameterNameHint(name, layer_names));
    }
    const ParameterInfo& info = ParameterTable()[index];
    const double value = OverrideValue(assignment, info.unit, option);
    if (std::string(info.group).empty()) {
      j[name] = value;
    } else {
      j[info.group][name] = value;
    }
  }
  try {
    return ParametersFromJson(j, "");
  } catch (const InputError& e) {
    throw InputError("", option, e.where() + ": " + e.detail());
  }
}

}  // namespace railid
