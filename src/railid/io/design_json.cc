// SPDX-License-Identifier: MIT
#include "railid/io/design_json.h"

#include <cmath>

#include "railid/io/params_json.h"

namespace railid {
namespace {

using nlohmann::ordered_json;

ordered_json DesignNumber(double x) {
  if (std::isinf(x) && x > 0) return "none in range";
  if (!std::isfinite(x)) return nullptr;
  return x;
}

ordered_json Numbers(const std::vector<double>& xs) {
  ordered_json a = ordered_json::array();
  for (double x : xs) a.push_back(DesignNumber(x));
  return a;
}

ordered_json ModesToJson(const SpectrumSet& set) {
  ordered_json out = ordered_json::array();
  for (std::size_t i = 0; i < set.speeds.size(); ++i) {
    const Spectrum& s = set.spectra[i];
    ordered_json at;
    at["v"] = set.speeds[i];
    at["fmax_hz"] = set.fmax_hz;
    at["certified"] = s.certified;
    at["certified_count"] = s.certified_count;
    ordered_json modes = ordered_json::array();
    for (const CoupledMode& m : s.modes) {
      modes.push_back({{"name", m.name},
                       {"frequency_hz", m.frequency_hz},
                       {"damping_ratio", m.damping_ratio},
                       {"multiplicity", m.multiplicity},
                       {"w", {m.w.real(), m.w.imag()}}});
    }
    at["modes"] = modes;
    out.push_back(at);
  }
  return out;
}

ordered_json Bounds(const DesignConstraint& c) {
  ordered_json b;
  b["min"] = c.min ? ordered_json(*c.min) : ordered_json(nullptr);
  b["max"] = c.max ? ordered_json(*c.max) : ordered_json(nullptr);
  return b;
}

ordered_json VariablesToJson(const Study& study) {
  ordered_json out = ordered_json::array();
  for (const DesignVariable& v : study.variables) {
    ordered_json set = ordered_json::array();
    for (int i : v.parameters) set.push_back(ParameterTable()[i].name);
    out.push_back({{"name", v.name},
                   {"set", set},
                   {"unit", v.unit},
                   {"bounds", {v.bounds[0], v.bounds[1]}},
                   {"scale", v.log_scale ? "log" : "linear"},
                   {"start", v.start}});
  }
  return out;
}

// The keys both result documents start with.
ordered_json Header(const Study& study, const char* format) {
  ordered_json j;
  j["format"] = format;
  j["study"] = study.file;
  j["description"] = study.description;
  return j;
}

}  // namespace

ordered_json QuantityValueToJson(const QuantityValue& q) {
  ordered_json j;
  j["value"] = DesignNumber(q.value);
  if (!q.speeds.empty()) {
    j["speeds"] = q.speeds;
    j["values"] = Numbers(q.values);
  }
  j["ok"] = q.ok;
  if (!q.ok) j["message"] = q.message;
  return j;
}

ordered_json TuneSummaryToJson(const Study& study, const TuneSummary& s) {
  ordered_json j = Header(study, "railid-tune/1");
  j["algorithm"] = {{"name", study.algorithm.name},
                    {"max_evaluations", study.algorithm.max_evaluations},
                    {"seed", study.algorithm.seed},
                    {"refine", study.algorithm.refine},
                    {"refine_evaluations", study.algorithm.refine_evaluations}};
  j["termination"] = s.Termination();
  j["stopped_by_error"] = s.stopped_by_error;
  j["evaluations"] = s.evaluations;
  j["failed_evaluations"] = s.failed_evaluations;
  ordered_json vars = VariablesToJson(study);
  for (std::size_t i = 0; i < vars.size(); ++i)
    vars[i]["optimum"] = s.optimum[i];
  j["variables"] = vars;
  ordered_json objective;
  objective["sense"] = study.objective.maximize ? "maximize" : "minimize";
  objective["before"] = DesignNumber(s.before.objective);
  objective["after"] = DesignNumber(s.after.objective);
  ordered_json terms = ordered_json::array();
  for (std::size_t t = 0; t < study.objective.terms.size(); ++t) {
    terms.push_back({{"quantity", s.before.terms[t].name},
                     {"weight", study.objective.terms[t].weight},
                     {"before", QuantityValueToJson(s.before.terms[t])},
                     {"after", QuantityValueToJson(s.after.terms[t])}});
  }
  objective["terms"] = terms;
  j["objective"] = objective;
  ordered_json constraints = ordered_json::array();
  for (std::size_t c = 0; c < study.constraints.size(); ++c) {
    ordered_json e = Bounds(study.constraints[c]);
    e["quantity"] = s.before.constraints[c].name;
    e["before"] = QuantityValueToJson(s.before.constraints[c]);
    e["before"]["violation"] = DesignNumber(s.before.violation[c]);
    e["after"] = QuantityValueToJson(s.after.constraints[c]);
    e["after"]["violation"] = DesignNumber(s.after.violation[c]);
    constraints.push_back(e);
  }
  j["constraints"] = constraints;
  j["feasible"] = {{"before", s.before.feasible}, {"after", s.after.feasible}};
  j["modes"] = {{"before", ModesToJson(s.before.spectra)},
                {"after", ModesToJson(s.after.spectra)}};
  j["params"] = ParametersToJson(s.params);
  ordered_json history;
  ordered_json x = ordered_json::array(), f = ordered_json::array(),
               g = ordered_json::array(), feasible = ordered_json::array();
  for (const TuneHistoryEntry& h : s.history) {
    x.push_back(h.x);
    f.push_back(DesignNumber(h.objective));
    g.push_back(h.max_violation == -1e300 ? ordered_json(nullptr)
                                          : DesignNumber(h.max_violation));
    feasible.push_back(h.feasible);
  }
  history["x"] = x;
  history["objective"] = f;
  history["max_violation"] = g;
  history["feasible"] = feasible;
  j["history"] = history;
  return j;
}

ordered_json SweepSummaryToJson(const Study& study, const SweepSummary& s) {
  ordered_json j = Header(study, "railid-sweep/1");
  j["sense"] = study.objective.maximize ? "maximize" : "minimize";
  j["variables"] = VariablesToJson(study);
  ordered_json axes = ordered_json::array();
  for (std::size_t a = 0; a < s.axes.size(); ++a) {
    const DesignVariable& v = study.variables[s.axis_variable[a]];
    axes.push_back(
        {{"variable", v.name}, {"unit", v.unit}, {"values", s.values[a]}});
  }
  j["axes"] = axes;
  std::vector<double> objective;
  ordered_json feasible = ordered_json::array(), ok = ordered_json::array();
  for (const CandidateEvaluation& e : s.points) {
    objective.push_back(e.objective);
    feasible.push_back(e.feasible);
    ok.push_back(e.ok);
  }
  j["objective"] = Numbers(objective);
  j["feasible"] = feasible;
  j["ok"] = ok;
  ordered_json quantities = ordered_json::array();
  const auto column = [&s](bool term, std::size_t i) {
    std::vector<double> values;
    for (const CandidateEvaluation& e : s.points)
      values.push_back(term ? e.terms[i].value : e.constraints[i].value);
    return Numbers(values);
  };
  for (std::size_t t = 0; t < study.objective.terms.size(); ++t) {
    quantities.push_back(
        {{"role", "objective"},
         {"name", QuantityName(study.objective.terms[t].quantity)},
         {"weight", study.objective.terms[t].weight},
         {"values", column(true, t)}});
  }
  for (std::size_t c = 0; c < study.constraints.size(); ++c) {
    ordered_json q = {{"role", "constraint"},
                      {"name", QuantityName(study.constraints[c].quantity)}};
    q.update(Bounds(study.constraints[c]));
    std::vector<double> violation;
    for (const CandidateEvaluation& e : s.points)
      violation.push_back(e.violation[c]);
    q["values"] = column(false, c);
    q["violation"] = Numbers(violation);
    quantities.push_back(q);
  }
  j["quantities"] = quantities;
  j["failed_points"] = s.failed_points;
  if (s.best_index >= 0) {
    const CandidateEvaluation& b = s.points[s.best_index];
    j["best"] = {{"index", s.best_index},
                 {"x", b.x},
                 {"objective", DesignNumber(b.objective)},
                 {"feasible", b.feasible}};
  }
  return j;
}

}  // namespace railid
