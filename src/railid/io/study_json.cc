// SPDX-License-Identifier: MIT
// The railid-study/1 loader (docs/study-format.md).
// GCC 12 raises false -Warray-bounds inside nlohmann::json's parser when
// JSON_DIAGNOSTICS is on (the corner check parses a written parameter set).
#pragma GCC diagnostic ignored "-Warray-bounds"
#include "railid/io/study_json.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/design/algorithms.h"
#include "railid/design/quantity_table.h"
#include "railid/design/study.h"
#include "railid/io/json_input.h"
#include "railid/io/params_json.h"

namespace railid {
namespace {

using nlohmann::json;

std::string Format(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::vector<std::string> QuantityNames() {
  std::vector<std::string> names;
  for (const QuantityInfo& info : QuantityTable()) names.push_back(info.name);
  return names;
}

std::string ReadString(const json& j,
                       const JsonPath& at,
                       const std::string& expected) {
  if (!j.is_string())
    at.Fail(DescribeJsonValue(j) + " is not a string: expected " + expected);
  return j.get<std::string>();
}

// One of `choices`, with "did you mean".
std::string ReadChoice(const json& j,
                       const JsonPath& at,
                       const std::vector<std::string>& choices,
                       const std::string& what) {
  const std::string s = ReadString(j, at, what);
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  const std::string close = ClosestName(s, choices);
  at.Fail(Quoted(s) + " is not a known " + what +
          (close.empty() ? "" : " (did you mean " + Quoted(close) + "?)") +
          "; expected one of " + list);
}

// [lo, hi] with lo < hi, both satisfying spec.
std::array<double, 2> ReadRange(const json& j,
                                const JsonPath& at,
                                const NumberSpec& spec) {
  if (!j.is_array() || j.size() != 2)
    at.Fail(DescribeJsonValue(j) + " is not a [lower, upper] pair: expected " +
            "two numbers in " + (spec.unit.empty() ? "-" : spec.unit));
  const std::array<double, 2> r = {ReadNumber(j[0], at.Child(0), spec),
                                   ReadNumber(j[1], at.Child(1), spec)};
  if (!(r[0] < r[1]))
    at.Fail("lower " + Format(r[0]) + " is not below upper " + Format(r[1]) +
            (spec.unit.empty() ? "" : " " + spec.unit));
  return r;
}

int ReadInteger(const json& j,
                const JsonPath& at,
                int lo,
                int hi,
                const std::string& what) {
  if (!j.is_number() || !std::isfinite(j.get<double>()) ||
      j.get<double>() != std::floor(j.get<double>()) || j.get<double>() < lo ||
      j.get<double>() > hi)
    at.Fail(DescribeJsonValue(j) + " is not a valid " + what +
            ": expected an integer in " + std::to_string(lo) + ".." +
            std::to_string(hi));
  return static_cast<int>(j.get<double>());
}

void ReadIrregularity(const json& j, const JsonPath& at, QuantitySpec* q) {
  ReadObjectKeys(j,
                 at,
                 "the irregularity",
                 {{"spectrum", true, "a spectrum name, e.g. german_low"},
                  {"wavelength_m", false},
                  {"scale", false}});
  std::vector<std::string> names;
  for (IrregularitySpectrum s : AllIrregularitySpectra())
    names.push_back(ToString(s));
  const std::string name =
      ReadChoice(j["spectrum"], at.Child("spectrum"), names, "spectrum");
  IrregularitySpectrumFromString(name, &q->spectrum);
  DefaultWavelengthBand(q->spectrum, &q->wavelength_min, &q->wavelength_max);
  if (j.contains("wavelength_m")) {
    const auto r = ReadRange(j["wavelength_m"],
                             at.Child("wavelength_m"),
                             {"wavelength", "m", NumberSign::kPositive});
    q->wavelength_min = r[0];
    q->wavelength_max = r[1];
  }
  q->psd_scale = ReadOptionalNumberMember(
      j, "scale", at, {"PSD scale factor", "", NumberSign::kPositive}, 1.0);
}

void ReadBand(const json& j, const JsonPath& at, QuantitySpec* q) {
  q->band_hz = ReadRange(j, at, {"frequency", "Hz", NumberSign::kNonNegative});
  if (q->band_hz[1] > 1e5)
    at.Fail("upper " + Format(q->band_hz[1]) +
            " Hz is out of range: expected at most 1e5 Hz");
}

void ReadSpeed(const json& j, const JsonPath& at, QuantitySpec* q) {
  q->speed = ReadNumber(j, at, {"speed", "m/s", NumberSign::kPositive});
}

void ReadSpeedRange(const json& j, const JsonPath& at, QuantitySpec* q) {
  const auto r = ReadRange(j, at, {"speed", "m/s", NumberSign::kNonNegative});
  q->v_min = r[0];
  q->v_max = r[1];
}

void ReadSteps(const json& j, const JsonPath& at, QuantitySpec* q) {
  q->steps = ReadInteger(j, at, 2, 10000, "number of speeds");
}

void ReadPoints(const json& j, const JsonPath& at, QuantitySpec* q) {
  q->points = ReadInteger(j, at, 3, 1000001, "number of quadrature points");
}

void ReadPosition(const json& j, const JsonPath& at, QuantitySpec* q) {
  const std::string p = ReadChoice(
      j, at, {"centre", "bogie1", "bogie2", "max"}, "carbody position");
  q->position = p == "centre"   ? CarbodyPosition::kCentre
                : p == "bogie1" ? CarbodyPosition::kBogie1
                : p == "bogie2" ? CarbodyPosition::kBogie2
                                : CarbodyPosition::kMax;
}

void ReadWeighting(const json& j, const JsonPath& at, QuantitySpec* q) {
  q->wb_weighting = ReadChoice(j, at, {"none", "Wb"}, "weighting") == "Wb";
}

void ReadStage(const json& j, const JsonPath& at, QuantitySpec* q) {
  const std::string s =
      ReadChoice(j, at, {"primary", "secondary", "total"}, "suspension stage");
  q->stage = s == "primary"     ? SuspensionStage::kPrimary
             : s == "secondary" ? SuspensionStage::kSecondary
                                : SuspensionStage::kTotal;
}

// How each QuantityOption (design/quantity_table.h) is spelt and read; the
// readers run in this order.
struct OptionFormat {
  QuantityOption option;
  const char* key;
  bool required;
  const char* hint;  ///< shown when a required key is missing
  void (*read)(const json& value, const JsonPath& at, QuantitySpec* q);
};

const OptionFormat kOptionFormats[] = {
    {QuantityOption::kBand, "band_hz", false, "", &ReadBand},
    {QuantityOption::kSpeed, "speed", false, "", &ReadSpeed},
    {QuantityOption::kSpeedRange,
     "speed_range",
     true,
     "[v_min, v_max] in m/s",
     &ReadSpeedRange},
    {QuantityOption::kSteps, "steps", false, "", &ReadSteps},
    {QuantityOption::kIrregularity,
     "irregularity",
     true,
     "{\"spectrum\": \"german_low\", ...}",
     &ReadIrregularity},
    {QuantityOption::kPoints, "points", false, "", &ReadPoints},
    {QuantityOption::kPosition, "position", false, "", &ReadPosition},
    {QuantityOption::kWeighting, "weighting", false, "", &ReadWeighting},
    {QuantityOption::kStage, "stage", false, "", &ReadStage},
};

const OptionFormat& FormatOf(QuantityOption option) {
  for (const OptionFormat& f : kOptionFormats) {
    if (f.option == option) return f;
  }
  RAILID_CHECK(false, "no key for a quantity option");
  return kOptionFormats[0];
}

// The quantity's row of the table, from j[name_key].
const QuantityInfo& ReadQuantityName(const json& j,
                                     const JsonPath& at,
                                     const std::string& name_key) {
  if (!j.is_object())
    at.Fail(DescribeJsonValue(j) + " is not an object: expected a quantity");
  if (!j.contains(name_key))
    at.Fail("missing key " + Quoted(name_key) + " (the quantity)");
  return *FindQuantity(
      ReadChoice(j[name_key], at.Child(name_key), QuantityNames(), "quantity"));
}

// A quantity named by j[name_key] with its options in the same object
// (`own` lists the caller's keys: "weight", "min", ...).
QuantitySpec ReadQuantity(const json& j,
                          const JsonPath& at,
                          const std::string& name_key,
                          const std::vector<KeySpec>& own) {
  const QuantityInfo& info = ReadQuantityName(j, at, name_key);
  QuantitySpec q;
  q.name = info.name;
  q.kind = info.kind;
  q.mode_name = info.mode_name;
  std::vector<KeySpec> keys = own;
  keys.emplace_back(name_key, true);
  for (QuantityOption option : info.options) {
    const OptionFormat& f = FormatOf(option);
    keys.emplace_back(f.key, f.required, f.hint);
  }
  ReadObjectKeys(j, at, "the " + q.name + " quantity", keys);
  for (const OptionFormat& f : kOptionFormats) {
    if (j.contains(f.key)) f.read(j[f.key], at.Child(f.key), &q);
  }
  return q;
}

DesignVariable ReadVariable(const std::string& name,
                            const json& j,
                            const JsonPath& at,
                            const Parameters<double>& p,
                            std::set<int>* used) {
  ReadObjectKeys(j,
                 at,
                 "the variable " + Quoted(name),
                 {{"set", true, "paper parameter names, e.g. [\"k5\", \"k6\"]"},
                  {"bounds", true, "[lower, upper] in the parameters' unit"},
                  {"scale", false},
                  {"start", false}});
  DesignVariable v;
  v.name = name;
  const JsonPath set_at = at.Child("set");
  if (!j["set"].is_array() || j["set"].empty())
    set_at.Fail(DescribeJsonValue(j["set"]) +
                " is not a list of parameter names: expected e.g. [\"k5\"]");
  std::vector<std::string> names;
  for (const auto& info : ParameterTable()) names.push_back(info.name);
  names.pop_back();  // "v": speeds come from "speeds"
  bool positive = false;
  for (std::size_t i = 0; i < j["set"].size(); ++i) {
    const std::string n =
        ReadChoice(j["set"][i], set_at.Child(i), names, "paper parameter");
    const int index = ParameterIndex(n);
    if (!used->insert(index).second)
      set_at.Child(i).Fail(Quoted(n) + " belongs to more than one variable");
    const ParameterInfo& info = ParameterTable()[index];
    if (!v.parameters.empty() && info.unit != v.unit)
      set_at.Child(i).Fail(Quoted(n) + " is in " + info.unit +
                           ", the set's first parameter in " + v.unit);
    v.unit = info.unit;
    positive = positive || info.constraint == ParameterInfo::kPositive;
    v.parameters.push_back(index);
  }
  const NumberSign sign =
      positive ? NumberSign::kPositive : NumberSign::kNonNegative;
  v.bounds = ReadRange(
      j["bounds"], at.Child("bounds"), {"bound of " + name, v.unit, sign});
  if (j.contains("scale")) {
    v.log_scale =
        ReadChoice(j["scale"], at.Child("scale"), {"linear", "log"}, "scale") ==
        "log";
    if (v.log_scale && !(v.bounds[0] > 0.0))
      at.Child("bounds").Fail("a log scale needs a positive lower bound, not " +
                              Format(v.bounds[0]) + " " + v.unit);
  }
  Parameters<double> base = p;
  v.start = std::clamp(
      ParameterByIndex(base, v.parameters[0]), v.bounds[0], v.bounds[1]);
  if (j.contains("start")) {
    v.start = ReadNumberMember(
        j, "start", at, {"start of " + name, v.unit, NumberSign::kAny});
    if (v.start < v.bounds[0] || v.start > v.bounds[1])
      at.Child("start").Fail(Format(v.start) + " " + v.unit +
                             " is outside the bounds [" + Format(v.bounds[0]) +
                             ", " + Format(v.bounds[1]) + "]");
  }
  return v;
}

void ReadObjective(const json& j, const JsonPath& at, Objective* o) {
  if (!j.is_object())
    at.Fail(DescribeJsonValue(j) + " is not an object: expected " +
            "{\"maximize\": QUANTITY, ...} or {\"minimize\": ...}");
  const bool max = j.contains("maximize"), min = j.contains("minimize");
  if (max == min)
    at.Fail("expected exactly one of \"maximize\" and \"minimize\"");
  o->maximize = max;
  const std::string key = max ? "maximize" : "minimize";
  const json& target = j[key];
  if (target.is_array()) {
    ReadObjectKeys(j, at, "the objective", {{key, true}});
    if (target.empty()) at.Child(key).Fail("empty weighted sum");
    for (std::size_t i = 0; i < target.size(); ++i) {
      const JsonPath term_at = at.Child(key).Child(i);
      ObjectiveTerm t;
      t.quantity = ReadQuantity(
          target[i], term_at, "quantity", {{"weight", true, "a number"}});
      t.weight = ReadNumberMember(
          target[i], "weight", term_at, {"weight", "", NumberSign::kAny});
      o->terms.push_back(t);
    }
  } else {
    o->terms.push_back({ReadQuantity(j, at, key, {}), 1.0});
  }
}

Parameters<double> ReadStudyParams(const json& j, const JsonPath& at) {
  if (j.is_string()) {
    const std::string path = ResolveReferencedFile(
        j,
        at,
        "the parameter file",
        "a railid parameter set (JSON, docs/parameters.md)");
    const Parameters<double> p = LoadParametersFile(path);
    RequireWinklerFoundation(p.track, "design-study", path);
    return p;
  }
  const Parameters<double> p = ParametersFromJson(j, at.file, at.pointer);
  RequireWinklerFoundation(p.track, "design-study", at.file, at.pointer);
  return p;
}

std::vector<DesignVariable> ReadVariables(const json& j,
                                          const JsonPath& at,
                                          const Parameters<double>& p) {
  if (!j.is_object() || j.empty())
    at.Fail(DescribeJsonValue(j) + " is not a non-empty object of variables");
  std::vector<DesignVariable> variables;
  std::set<int> used;
  for (const auto& [name, value] : j.items())
    variables.push_back(ReadVariable(name, value, at.Child(name), p, &used));
  return variables;
}

DesignConstraint ReadConstraint(const json& c, const JsonPath& at) {
  DesignConstraint dc;
  dc.quantity =
      ReadQuantity(c, at, "quantity", {{"min", false}, {"max", false}});
  const NumberSpec bound{"bound of " + dc.quantity.name, "", NumberSign::kAny};
  if (c.contains("min")) dc.min = ReadNumberMember(c, "min", at, bound);
  if (c.contains("max")) dc.max = ReadNumberMember(c, "max", at, bound);
  if (!dc.min && !dc.max)
    at.Fail("a constraint needs \"min\", \"max\" or both");
  if (dc.min && dc.max && !(*dc.min <= *dc.max))
    at.Fail("min " + Format(*dc.min) + " is above max " + Format(*dc.max));
  return dc;
}

std::vector<DesignConstraint> ReadConstraints(const json& j,
                                              const JsonPath& at) {
  if (!j.is_array()) at.Fail(DescribeJsonValue(j) + " is not an array");
  std::vector<DesignConstraint> constraints;
  for (std::size_t i = 0; i < j.size(); ++i)
    constraints.push_back(ReadConstraint(j[i], at.Child(i)));
  return constraints;
}

std::vector<double> ReadSpeeds(const json& j, const JsonPath& at) {
  if (!j.is_array() || j.empty())
    at.Fail(DescribeJsonValue(j) +
            " is not a non-empty array of speeds in m/s");
  std::vector<double> speeds;
  for (std::size_t i = 0; i < j.size(); ++i)
    speeds.push_back(
        ReadNumber(j[i], at.Child(i), {"speed", "m/s", NumberSign::kPositive}));
  return speeds;
}

// The "algorithm" object; `constrained` says whether the study has
// constraints, which some algorithms cannot handle.
AlgorithmSpec ReadAlgorithm(const json& a,
                            const JsonPath& a_at,
                            bool constrained) {
  ReadObjectKeys(a,
                 a_at,
                 "the algorithm",
                 {{"name", true, "an NLopt name, e.g. GN_ISRES"},
                  {"max_evaluations", false},
                  {"seed", false},
                  {"xtol_rel", false},
                  {"population", false},
                  {"refine", false},
                  {"refine_evaluations", false}});
  AlgorithmSpec spec;
  const std::vector<std::string> names = {
      "GN_ISRES", "GN_DIRECT_L", "GN_CRS2_LM", "LN_COBYLA", "LN_BOBYQA"};
  spec.name =
      ReadChoice(a["name"], a_at.Child("name"), names, "NLopt algorithm");
  if (a.contains("max_evaluations"))
    spec.max_evaluations = ReadInteger(a["max_evaluations"],
                                       a_at.Child("max_evaluations"),
                                       1,
                                       10000000,
                                       "evaluation budget");
  if (a.contains("seed"))
    spec.seed = static_cast<uint64_t>(
        ReadInteger(a["seed"], a_at.Child("seed"), 0, 2147483647, "seed"));
  spec.xtol_rel = ReadOptionalNumberMember(
      a,
      "xtol_rel",
      a_at,
      {"relative tolerance", "", NumberSign::kPositive},
      spec.xtol_rel);
  if (a.contains("population"))
    spec.population = ReadInteger(
        a["population"], a_at.Child("population"), 1, 100000, "population");
  if (a.contains("refine")) {
    spec.refine = ReadChoice(a["refine"],
                             a_at.Child("refine"),
                             {"LN_COBYLA", "LN_BOBYQA"},
                             "local refinement algorithm");
    spec.refine_evaluations = 200;
  }
  if (a.contains("refine_evaluations"))
    spec.refine_evaluations = ReadInteger(a["refine_evaluations"],
                                          a_at.Child("refine_evaluations"),
                                          1,
                                          10000000,
                                          "refinement budget");
  bool handles = false;
  for (const std::string& n : {spec.name, spec.refine}) {
    if (!n.empty() && KnownAlgorithm(n, &handles) && !handles && constrained)
      a_at.Child(n == spec.name ? "name" : "refine")
          .Fail(Quoted(n) + " cannot handle the study's constraints: use " +
                "GN_ISRES or LN_COBYLA");
  }
  return spec;
}

// Every corner of the design box must be a valid parameter set (the
// l-geometry, finiteness); the loader of parameter files judges.
void CheckCorners(const Study& s, const std::string& file) {
  const std::size_t n = s.variables.size();
  if (n > 12) return;
  for (std::size_t corner = 0; corner < (std::size_t{1} << n); ++corner) {
    std::vector<double> x;
    for (std::size_t i = 0; i < n; ++i)
      x.push_back(s.variables[i].bounds[(corner >> i) & 1]);
    ParametersFromJson(
        json::parse(ParametersToJson(ApplyVariables(s, x)).dump()),
        file + " (a corner of the variables' bounds)",
        "/params");
  }
}

}  // namespace

Study StudyFromJson(const json& j, const std::string& file) {
  const JsonPath root{file, ""};
  // The format first: another version's keys would only confuse.
  if (j.is_object() && j.contains("format") && j["format"] != kStudyFormat)
    root.Child("format").Fail(DescribeJsonValue(j["format"]) +
                              " is not supported: expected \"" + kStudyFormat +
                              "\"");
  ReadObjectKeys(j,
                 root,
                 "the study",
                 {{"format", true, kStudyFormat},
                  {"description", false},
                  {"params", true, "a parameter set or a file name"},
                  {"variables", true, "{\"NAME\": {\"set\", \"bounds\"}}"},
                  {"objective", true, "{\"maximize\": QUANTITY}"},
                  {"constraints", false},
                  {"speeds", true, "speeds in m/s"},
                  {"algorithm", false}});
  Study s;
  s.file = file;
  if (j.contains("description"))
    s.description =
        ReadString(j["description"], root.Child("description"), "a string");
  s.params = ReadStudyParams(j["params"], root.Child("params"));
  s.variables =
      ReadVariables(j["variables"], root.Child("variables"), s.params);
  ReadObjective(j["objective"], root.Child("objective"), &s.objective);
  if (j.contains("constraints"))
    s.constraints =
        ReadConstraints(j["constraints"], root.Child("constraints"));
  s.speeds = ReadSpeeds(j["speeds"], root.Child("speeds"));
  if (j.contains("algorithm")) {
    s.algorithm = ReadAlgorithm(
        j["algorithm"], root.Child("algorithm"), !s.constraints.empty());
  } else {
    s.algorithm.name = s.constraints.empty() ? "GN_DIRECT_L" : "GN_ISRES";
  }
  CheckCorners(s, file);
  return s;
}

Study LoadStudyFile(const std::string& path) {
  return StudyFromText(ReadTextFile(path), path);
}

Study StudyFromText(const std::string& text, const std::string& file) {
  return StudyFromJson(ParseJsonText(text, file), file);
}

}  // namespace railid
