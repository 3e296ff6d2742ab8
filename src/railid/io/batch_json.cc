// SPDX-License-Identifier: MIT
#include "railid/io/batch_json.h"

#include <filesystem>

#include "railid/core/check.h"
#include "railid/identification/fit.h"
#include "railid/io/json_input.h"

namespace railid {

std::string BatchOutputPath(const BatchPlan& plan, const std::string& name) {
  return (std::filesystem::path(plan.out_dir) / name).string();
}

std::string BatchPlanToJson(const BatchPlan& plan) {
  nlohmann::ordered_json j;
  j["list_file"] = plan.list_file;
  j["out_dir"] = plan.out_dir;
  j["start"] = plan.start;
  j["entries"] = nlohmann::ordered_json::array();
  for (const BatchEntry& e : plan.entries) {
    j["entries"].push_back(
        {{"dataset", e.dataset}, {"line", e.line}, {"output", e.output}});
  }
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

BatchPlan BatchPlanFromJson(const std::string& text) {
  const nlohmann::json j = ParseJsonText(text, "batch plan");
  BatchPlan plan;
  plan.list_file = j.at("list_file").get<std::string>();
  plan.out_dir = j.at("out_dir").get<std::string>();
  plan.start = j.at("start").get<std::vector<std::string>>();
  for (const nlohmann::json& e : j.at("entries")) {
    BatchEntry entry;
    entry.dataset = e.at("dataset").get<std::string>();
    entry.line = e.at("line").get<int>();
    entry.output = e.at("output").get<std::string>();
    plan.entries.push_back(entry);
  }
  return plan;
}

BatchStatus BatchStatusOfTermination(const std::string& termination) {
  const auto starts = [&](TerminationKind kind) {
    const std::string name = ToString(kind);
    return termination.compare(0, name.size() + 1, name + ":") == 0;
  };
  if (starts(TerminationKind::kConverged)) return BatchStatus::kConverged;
  if (starts(TerminationKind::kNoConvergence))
    return BatchStatus::kNotConverged;
  return BatchStatus::kFailed;
}

nlohmann::ordered_json BatchSummaryToJson(const BatchPlan& plan,
                                          const std::vector<std::string>& fits,
                                          uint64_t seed) {
  using json = nlohmann::ordered_json;
  RAILID_CHECK(
      fits.size() == plan.entries.size(),
      fits.size() << " results for " << plan.entries.size() << " datasets");
  json datasets = json::array();
  int converged = 0, not_explained = 0;
  for (std::size_t k = 0; k < fits.size(); ++k) {
    const nlohmann::json fit =
        ParseJsonText(fits[k], BatchOutputPath(plan, plan.entries[k].output));
    const std::string termination = fit.at("termination").get<std::string>();
    const BatchStatus status = BatchStatusOfTermination(termination);
    if (status == BatchStatus::kConverged) ++converged;
    const std::string verdict =
        fit.contains("verdict")
            ? fit.at("verdict").at("verdict").get<std::string>()
            : std::string(ToString(FitVerdict::kNotExplained));
    if (verdict == ToString(FitVerdict::kNotExplained)) ++not_explained;
    datasets.push_back(
        {{"dataset", plan.entries[k].dataset},
         {"line", plan.entries[k].line},
         {"output", plan.entries[k].output},
         {"status", ToString(status)},
         {"termination", termination},
         {"method", fit.at("method").get<std::string>()},
         {"model_check",
          fit.at("model_check").at("verdict").get<std::string>()},
         {"verdict", verdict},
         {"seed", seed}});
  }
  json out;
  out["format"] = kBatchFormat;
  out["list"] = plan.list_file;
  out["count"] = fits.size();
  out["converged"] = converged;
  out["not_explained"] = not_explained;
  out["datasets"] = datasets;
  return out;
}

}  // namespace railid
