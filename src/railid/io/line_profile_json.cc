// SPDX-License-Identifier: MIT
#include "railid/io/line_profile_json.h"

#include <cmath>
#include <string>

#include "railid/core/check.h"
#include "railid/identification/residual_diagnostics.h"

namespace railid {
namespace {

using nlohmann::ordered_json;

// NaN and infinities are not JSON: they become null.
ordered_json NumberOrNull(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(); }

}  // namespace

ordered_json WindowResultToJson(const WindowResult& r) {
  ordered_json out = ordered_json::object();
  out["index"] = r.window.index;
  out["x_start"] = r.window.x_start;
  out["x_end"] = r.window.x_end;
  out["samples"] = r.window.samples;
  out["status"] = ToString(r.status);
  if (!r.reason.empty()) out["reason"] = r.reason;
  ordered_json start = ordered_json::object();
  for (std::size_t m = 0; m < r.names.size(); ++m)
    start[r.names[m]] = NumberOrNull(r.start[m]);
  out["start"] = std::move(start);
  if (r.status != WindowStatus::kOk) return out;
  ordered_json estimates = ordered_json::object(), std_error = ordered_json::object(),
       ci95 = ordered_json::object(), identifiable = ordered_json::object();
  for (std::size_t m = 0; m < r.names.size(); ++m) {
    estimates[r.names[m]] = NumberOrNull(r.estimate[m]);
    std_error[r.names[m]] = NumberOrNull(r.std_error[m]);
    ci95[r.names[m]] =
        ordered_json::array({NumberOrNull(r.ci95[m][0]), NumberOrNull(r.ci95[m][1])});
    identifiable[r.names[m]] = static_cast<bool>(r.identifiable[m]);
  }
  out["estimates"] = std::move(estimates);
  out["std_error"] = std::move(std_error);
  out["ci95"] = std::move(ci95);
  out["identifiable"] = std::move(identifiable);
  out["fit_quality"] = {{"nrmse",
                         ordered_json::array({NumberOrNull(r.nrmse[0]),
                                      NumberOrNull(r.nrmse[1]),
                                      NumberOrNull(r.nrmse[2]),
                                      NumberOrNull(r.nrmse[3])})},
                        {"model_check", ToString(r.model_check)},
                        {"termination", r.termination.ToString()},
                        {"iterations", r.iterations},
                        {"cost", NumberOrNull(r.cost)}};
  out["verdict"] = ToString(r.verdict);
  if (!r.problems.empty()) out["problems"] = r.problems;
  out["method"] = ToString(r.method);
  if (r.fallback.ran) {
    out["fallback"] = ToString(FitMethod::kGlobal);
    out["fallback_reason"] = r.fallback.detail;
    out["fallback_kept"] = ToString(r.fallback.kept);
  }
  return out;
}

ordered_json LineProfileToJson(const LineProfileSummary& s,
                       const LineProfileOptions& o,
                       const Dataset& dataset) {
  ordered_json out = ordered_json::object();
  out["format"] = kLineProfileFormat;
  out["dataset"] = dataset.file;
  if (!dataset.description.empty()) out["description"] = dataset.description;
  ordered_json options = ordered_json::object();
  options["window_m"] = o.window;
  options["step_m"] = o.step;
  options["chain"] = o.chain;
  options["free"] = s.plan.free;
  options["method"] = ToString(o.fit.method.value_or(FitMethod::kLocal));
  options["seed"] = o.fit.seed;
  if (!o.fit.check_plausibility) options["plausibility_checks"] = "skipped";
  if (o.fit.band_hz) {
    options["band_hz"] = *o.fit.band_hz;
  } else if (dataset.fit && dataset.fit->band_hz) {
    options["band_hz"] = *dataset.fit->band_hz;
  } else {
    options["band_hz"] = ResidualOptions{}.band_hz;
  }
  options["poor_nrmse"] = o.poor_nrmse;
  options["fallback"] = o.fallback;
  out["options"] = std::move(options);
  out["convention"] =
      "window k covers the carbody-centre positions [x_start, x_end) = "
      "[x0 + k step, x0 + k step + window) m, x = x0 + v t; only whole "
      "windows are fitted";
  out["v"] = dataset.params.v;
  out["dropped_tail_m"] = s.plan.dropped_tail_m;
  ordered_json windows = ordered_json::array();
  for (const WindowResult& r : s.windows)
    windows.push_back(WindowResultToJson(r));
  out["windows"] = std::move(windows);
  out["summary"] = {{"windows", s.windows.size()},
                    {"ok", s.ok},
                    {"not_explained", s.not_explained},
                    {"bad_data", s.bad_data},
                    {"failed", s.failed},
                    {"fallback", s.fallbacks}};
  return out;
}

std::string FitChainToJsonText(const Dataset& dataset,
                               const ProfilePlan& plan,
                               int chain_index,
                               const LineProfileOptions& options) {
  ordered_json windows = ordered_json::array();
  for (const WindowResult& r : FitChain(dataset, plan, chain_index, options))
    windows.push_back(WindowResultToJson(r));
  return windows.dump();
}

ordered_json LineProfileFromChainTexts(const ProfilePlan& plan,
                               const LineProfileOptions& options,
                               const Dataset& dataset,
                               const std::vector<std::string>& chains) {
  LineProfileSummary empty;
  empty.plan = plan;
  ordered_json out = LineProfileToJson(empty, options, dataset);
  ordered_json windows = ordered_json::array();
  int ok = 0, bad_data = 0, failed = 0, fallbacks = 0, not_explained = 0;
  for (const std::string& text : chains) {
    for (ordered_json& w : ordered_json::parse(text)) {
      const std::string status = w.at("status").get<std::string>();
      ok += status == ToString(WindowStatus::kOk);
      bad_data += status == ToString(WindowStatus::kBadData);
      failed += status == ToString(WindowStatus::kFailed);
      fallbacks += w.contains("fallback");
      not_explained +=
          w.contains("verdict") && w.at("verdict").get<std::string>() ==
                                       ToString(FitVerdict::kNotExplained);
      windows.push_back(std::move(w));
    }
  }
  RAILID_CHECK(windows.size() == plan.windows.size(),
               windows.size() << " windows from the chains, "
                              << plan.windows.size() << " planned");
  out["summary"] = {{"windows", windows.size()},
                    {"ok", ok},
                    {"not_explained", not_explained},
                    {"bad_data", bad_data},
                    {"failed", failed},
                    {"fallback", fallbacks}};
  out["windows"] = std::move(windows);
  return out;
}

}  // namespace railid
