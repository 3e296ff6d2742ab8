// SPDX-License-Identifier: MIT
#include "railid/io/fit_json.h"

#include <cmath>

#include "railid/io/params_json.h"

namespace railid {
namespace {

// NaN and infinities are not JSON: they become null.
nlohmann::ordered_json Number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x)
                          : nlohmann::ordered_json();
}

// Wheels are numbered 1..4 in results, as in the paper.
nlohmann::ordered_json ModelCheckToJson(const ResidualDiagnostics& d) {
  using json = nlohmann::ordered_json;
  json out;
  out["verdict"] = ToString(d.verdict);
  out["mismatch"] = d.mismatch;
  out["false_alarm"] = d.false_alarm;
  out["notes"] = d.notes;
  const auto four = [](const std::array<double, 4>& x) {
    return json::array(
        {Number(x[0]), Number(x[1]), Number(x[2]), Number(x[3])});
  };
  out["noise_sigma"] = four(d.noise_sigma);
  out["residual_sigma"] = four(d.residual_sigma);
  out["unexplained_fraction"] = four(d.unexplained_fraction);
  if (d.verdict == ModelVerdict::kNotTested) return out;
  const BandCheck& b = d.worst_band;
  out["flatness"] = {{"passed", d.flat},
                     {"wheel", b.wheel + 1},
                     {"band_hz", json::array({b.f_lo, b.f_hi})},
                     {"ratio", Number(b.ratio)},
                     {"limit", Number(b.threshold)}};
  json lines = {{"passed", d.no_lines},
                {"spacing_m", d.sleeper_spacing},
                {"tests", d.lines.size()}};
  const LineCheck* strongest = nullptr;
  for (const LineCheck& l : d.lines) {
    if (strongest == nullptr ||
        l.ratio / l.threshold > strongest->ratio / strongest->threshold)
      strongest = &l;
  }
  if (strongest != nullptr) {
    lines["strongest"] = {{"harmonic", strongest->harmonic},
                          {"frequency_hz", strongest->frequency_hz},
                          {"wheel", strongest->wheel + 1},
                          {"ratio", Number(strongest->ratio)},
                          {"limit", Number(strongest->threshold)}};
  }
  out["sleeper_lines"] = lines;
  json pairs = json::array();
  for (const PairCheck& p : d.pairs) {
    pairs.push_back({{"wheels", json::array({p.wheel_a + 1, p.wheel_b + 1})},
                     {"rho", Number(p.correlation)},
                     {"lag_s", p.lag_s}});
  }
  out["wheel_correlation"] = {{"passed", d.independent},
                              {"limit", Number(d.correlation_threshold)},
                              {"pairs", pairs}};
  return out;
}

}  // namespace

nlohmann::ordered_json FitSummaryToJson(const FitSummary& s,
                                        const Dataset& dataset) {
  using json = nlohmann::ordered_json;
  json out;
  out["format"] = "railid-fit/1";
  out["dataset"] = dataset.file;
  const std::size_t n = s.free.size();
  const Uncertainty& u = s.uncertainty;
  json names = json::array(), estimates, std_error, ci95, identifiable, notes,
       initial, bounds, truth = json::object();
  for (std::size_t m = 0; m < n; ++m) {
    const std::string& name = s.free[m].name;
    names.push_back(name);
    estimates[name] = Number(s.estimate[m]);
    std_error[name] = Number(u.std_error[m]);
    ci95[name] = json::array({Number(u.ci95[m][0]), Number(u.ci95[m][1])});
    identifiable[name] = static_cast<bool>(u.identifiable[m]);
    if (!u.identifiability_notes[m].empty())
      notes[name] = u.identifiability_notes[m];
    initial[name] = s.initial[m];
    bounds[name] = json::array({s.free[m].lower, s.free[m].upper});
    for (const auto& [truth_name, value] : dataset.truth) {
      if (truth_name == name) truth[name] = value;
    }
  }
  out["parameters"] = names;
  out["units"] = [&] {
    json units;
    for (const FreeParameter& f : s.free) units[f.name] = f.unit;
    return units;
  }();
  out["estimates"] = estimates;
  out["std_error"] = std_error;
  out["ci95"] = ci95;
  json correlation = json::array();
  for (const auto& row : u.correlation) {
    json r = json::array();
    for (double x : row) r.push_back(Number(x));
    correlation.push_back(r);
  }
  out["correlation"] = correlation;
  out["identifiable"] = identifiable;
  if (!notes.empty()) out["identifiability_notes"] = notes;
  out["initial"] = initial;
  out["bounds"] = bounds;
  if (!truth.empty()) out["truth"] = truth;
  if (!s.notes.empty()) out["notes"] = s.notes;
  out["cost"] = s.local.cost;
  out["sigma"] = u.sigma;
  out["num_residuals"] = s.num_residuals;
  out["loss"] = ToString(s.local.loss);
  out["method"] = ToString(s.method);
  out["seed"] = s.seed;
  // Written only when skipped, so results of checked fits are unchanged.
  if (!s.plausibility_checked) out["plausibility_checks"] = "skipped";
  out["termination"] = s.local.termination.ToString();
  out["iterations"] = s.local.iterations;
  out["evaluations"] = s.evaluations;
  if (s.global.ran) {
    json best;
    for (std::size_t m = 0; m < n; ++m) best[s.free[m].name] = s.global.best[m];
    out["global"] = {{"algorithm", ToString(s.global.algorithm)},
                     {"evaluations", s.global.evaluations},
                     {"best_cost_band_power", s.global.cost},
                     {"best", best}};
  }
  const std::array<double, 4>& nrmse = s.quality.nrmse_time;
  out["fit_quality"] = {
      {"nrmse_time", json::array({nrmse[0], nrmse[1], nrmse[2], nrmse[3]})},
      {"band_hz", json::array({s.band_hz[0], s.band_hz[1]})},
      {"lead_in_s", s.lead_in},
      {"skipped_samples", s.skipped_samples},
      {"transient_parameters", s.transient_parameters}};
  out["model_check"] = ModelCheckToJson(s.quality.model_check);
  if (s.registration.ran) {
    const RegistrationSearch& r = s.registration.search;
    out["registration_search"] = {{"speeds", r.speeds},
                                  {"lags", r.lags},
                                  {"speed", r.speed},
                                  {"dx_irregularity", r.offset_m},
                                  {"correlation", r.correlation}};
  }
  if (s.quality.registration_checked) {
    const RegistrationSearch& r = s.quality.registration;
    out["registration_check"] = {{"misregistered", r.significant},
                                 {"best_speed", r.speed},
                                 {"best_dx_irregularity", r.offset_m},
                                 {"rss_drop", r.improvement}};
  }
  out["verdict"] = {{"verdict", ToString(s.assessment.verdict)},
                    {"problems", s.assessment.problems},
                    {"causes", s.assessment.causes}};
  out["cost_history"] = s.local.cost_history;
  out["params"] = ParametersToJson(s.params);
  return out;
}

nlohmann::ordered_json FitModelToJson(const FitSummary& summary,
                                      const Dataset& dataset) {
  nlohmann::ordered_json model;
  model["format"] = kFitModelFormat;
  model["sample_rate"] = dataset.record.sample_rate;
  if (summary.skipped_samples > 0)
    model["first_sample"] = summary.skipped_samples;
  model["contact_force"] = summary.quality.model_record;
  // The stages of cost_history (the band-power cost is dimensionless, the
  // record costs are in N^2), for the plot of the cost history.
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const auto& [first, name] : summary.local.stage_starts)
    stages.push_back({{"name", name}, {"first", first}});
  model["cost_stages"] = stages;
  return model;
}

}  // namespace railid
