// SPDX-License-Identifier: MIT
#include "fit_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "output.h"
#include "railid/core/error.h"
#include "railid/identification/fit.h"
#include "railid/identification/fit_json.h"
#include "railid/io/atomic_file.h"
#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"

namespace railid::cli {
namespace {

struct Options {
  std::string dataset_path;
  std::vector<std::string> free;
  std::string method;  // "" = automatic
  std::vector<double> band;
  std::string loss = "none";
  std::string algorithm = "direct_l";
  int evaluations = 400;
  uint64_t seed = 1;
  double sleeper_spacing = 0.6;
  std::vector<std::string> bounds;
  std::vector<std::string> start;
  std::string out_path;
  std::string plot_dir;
  bool verbose = false;
  bool quiet = false;
};

// "s=1e7:1e9" -> ("s", {1e7, 1e9}).
std::pair<std::string, std::array<double, 2>> ParseBound(
    const std::string& text) {
  const std::size_t eq = text.find('='), colon = text.find(':');
  const auto fail = [&] {
    throw InputError("",
                     "--bounds",
                     "\"" + text +
                         "\": expected NAME=LOWER:UPPER in the parameter's SI "
                         "unit, e.g. s=1e7:1e9");
  };
  if (eq == std::string::npos || colon == std::string::npos || colon < eq)
    fail();
  std::array<double, 2> b{};
  try {
    std::size_t used = 0;
    const std::string lo = text.substr(eq + 1, colon - eq - 1);
    const std::string hi = text.substr(colon + 1);
    b[0] = std::stod(lo, &used);
    if (used != lo.size()) fail();
    b[1] = std::stod(hi, &used);
    if (used != hi.size()) fail();
  } catch (const std::logic_error&) {
    fail();
  }
  return {text.substr(0, eq), b};
}

void Run(const Options& a) {
  CheckOutputPath(a.out_path, {a.dataset_path});
  FitOptions o;
  o.free = a.free;
  if (a.method == "local") {
    o.method = FitMethod::kLocal;
  } else if (a.method == "global") {
    o.method = FitMethod::kGlobal;
  } else if (!a.method.empty()) {
    throw InputError(
        "", "--method", "\"" + a.method + "\": expected local or global");
  }
  if (!a.band.empty()) {
    if (a.band.size() != 2 || !(a.band[0] >= 0.0 && a.band[0] < a.band[1]))
      throw InputError(
          "", "--band", "expected F_LO,F_HI in Hz with 0 <= F_LO < F_HI");
    o.band_hz = std::array<double, 2>{a.band[0], a.band[1]};
  }
  if (a.loss == "none") {
    o.loss = FitLoss::kNone;
  } else if (a.loss == "huber") {
    o.loss = FitLoss::kHuber;
  } else if (a.loss == "cauchy") {
    o.loss = FitLoss::kCauchy;
  } else {
    throw InputError(
        "", "--loss", "\"" + a.loss + "\": expected none, huber or cauchy");
  }
  const std::vector<std::pair<std::string, GlobalAlgorithm>> algorithms = {
      {"direct_l", GlobalAlgorithm::kDirectL},
      {"crs2_lm", GlobalAlgorithm::kCrs2Lm},
      {"mlsl_lds", GlobalAlgorithm::kMlslLds},
      {"isres", GlobalAlgorithm::kIsres}};
  bool known = false;
  for (const auto& [name, value] : algorithms) {
    if (name == a.algorithm) {
      o.algorithm = value;
      known = true;
    }
  }
  if (!known) {
    throw InputError("",
                     "--algorithm",
                     "\"" + a.algorithm +
                         "\": expected direct_l, crs2_lm, mlsl_lds or isres");
  }
  if (a.evaluations < 1 || a.evaluations > 1000000)
    throw InputError("", "--evaluations", "expected 1..1e6 evaluations");
  o.global_evaluations = a.evaluations;
  o.seed = a.seed;
  if (!(a.sleeper_spacing >= 0.0) || !std::isfinite(a.sleeper_spacing)) {
    throw InputError("",
                     "--sleeper-spacing",
                     std::to_string(a.sleeper_spacing) +
                         " m: expected a spacing >= 0 m (0: no line test)");
  }
  o.model_check.sleeper_spacing = a.sleeper_spacing;
  for (const std::string& b : a.bounds) o.bounds.push_back(ParseBound(b));
  const bool progress = !a.quiet && (a.verbose || ::isatty(2));
  if (progress) {
    o.progress = [](const std::string& line) {
      std::cerr << "identify fit: " << line << "\n";
    };
  }
  Dataset dataset = LoadDatasetFile(a.dataset_path);
  dataset.params = ApplyParameterOverrides(dataset.params, a.start, "--start");
  const std::string capability = DescribeDatasetCapabilities(dataset);
  if (!dataset.irregularity) {
    throw InputError(a.dataset_path, "/irregularity", capability);
  }
  CheckFitInputs(dataset, o);  // before the first line on stderr
  if (!a.quiet) {
    std::fprintf(
        stderr,
        "identify fit: %s: %zu samples per wheel at %g Hz, v = %g m/s\n",
        a.dataset_path.c_str(),
        dataset.record.size(),
        dataset.record.sample_rate,
        dataset.params.v);
  }
  const FitSummary s = Fit(dataset, o);
  if (!a.plot_dir.empty()) std::filesystem::create_directories(a.plot_dir);
  const nlohmann::ordered_json result = FitSummaryToJson(s, dataset);
  WriteResult(result.dump(2) + "\n", a.out_path);
  if (!a.quiet) {
    std::fprintf(stderr,
                 "identify fit: %s search, %d evaluations, %d iterations, "
                 "%.2f s; noise sigma %.4g N; nrmse %.3g %.3g %.3g %.3g\n",
                 s.method == FitMethod::kGlobal ? "global + local" : "local",
                 s.evaluations,
                 s.iterations,
                 s.time_s,
                 s.sigma,
                 s.nrmse_time[0],
                 s.nrmse_time[1],
                 s.nrmse_time[2],
                 s.nrmse_time[3]);
    for (std::size_t m = 0; m < s.free.size(); ++m) {
      std::fprintf(stderr,
                   "  %-6s %.6e %s  +- %.3e  95%% [%.6e, %.6e]%s\n",
                   s.free[m].name.c_str(),
                   s.estimate[m],
                   s.free[m].unit,
                   s.std_error[m],
                   s.ci95[m][0],
                   s.ci95[m][1],
                   s.identifiable[m]
                       ? ""
                       : ("  NOT IDENTIFIABLE from this record: " +
                          s.identifiability_notes[m])
                             .c_str());
    }
    std::fprintf(stderr,
                 "identify fit: model check: %s\n",
                 s.model_check.verdict.c_str());
    for (const std::string& note : s.model_check.notes)
      std::fprintf(stderr, "  %s\n", note.c_str());
  }
  if (!a.plot_dir.empty()) {
    const std::string result_path = a.plot_dir + "/fit.json";
    WriteFileAtomically(result_path, result.dump(2) + "\n");
    nlohmann::ordered_json model;
    model["format"] = "railid-fit-model/1";
    model["sample_rate"] = dataset.record.sample_rate;
    model["contact_force"] = s.model_record;
    WriteFileAtomically(a.plot_dir + "/model.json", model.dump() + "\n");
    const std::string command =
        std::string("/usr/bin/python3 ") + RAILID_TOOLS_DIR + "/plot_fit.py '" +
        a.dataset_path + "' '" + result_path + "' --out '" + a.plot_dir + "'";
    if (std::system(command.c_str()) != 0) {
      throw InputError("",
                       "--plot",
                       "tools/plot_fit.py failed to draw into " + a.plot_dir +
                           " (matplotlib from /usr/bin/python3 is needed)");
    }
    if (!a.quiet)
      std::fprintf(stderr, "identify fit: plots in %s\n", a.plot_dir.c_str());
  }
}

}  // namespace

void AddFitCommand(CLI::App& app) {
  auto a = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "fit",
      "Fit track and contact parameters to a force record (railid-dataset/1 "
      "in, railid-fit/1 out)");
  cmd->add_option("dataset", a->dataset_path, "Dataset file (JSON)")
      ->required()
      ->type_name("DATASET");
  cmd->add_option(
         "--free", a->free, "Parameters to fit (paper names), e.g. s,k,sH,kH")
      ->delimiter(',');
  cmd->add_option(
      "--method",
      a->method,
      "local (Ceres) or global (NLopt, then Ceres); default: global "
      "when the dataset bounds every free parameter");
  cmd->add_option("--band", a->band, "Residual band F_LO,F_HI [Hz]")
      ->delimiter(',');
  cmd->add_option("--loss", a->loss, "none, huber or cauchy")
      ->capture_default_str();
  cmd->add_option("--algorithm",
                  a->algorithm,
                  "Global search: direct_l, crs2_lm, mlsl_lds, isres")
      ->capture_default_str();
  cmd->add_option(
         "--evaluations", a->evaluations, "Budget of the global search")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of stochastic global algorithms")
      ->capture_default_str();
  cmd->add_option("--bounds",
                  a->bounds,
                  "Bounds NAME=LOWER:UPPER[,...] in SI units (override the "
                  "dataset's and the built-in ones)")
      ->delimiter(',');
  cmd->add_option(
         "--start",
         a->start,
         "Initial values NAME=VALUE[,...] (default: the dataset's params)")
      ->delimiter(',');
  cmd->add_option("--sleeper-spacing",
                  a->sleeper_spacing,
                  "Sleeper spacing a of the residual's line test at n v / a "
                  "[m]; 0: no line test")
      ->capture_default_str();
  cmd->add_option("--out", a->out_path, "Write the result to FILE (atomically)")
      ->type_name("FILE");
  cmd->add_option("--plot", a->plot_dir, "Write fit.json and PNG plots to DIR")
      ->type_name("DIR");
  cmd->add_flag("-v,--verbose", a->verbose, "Progress lines on stderr");
  cmd->add_flag("-q,--quiet", a->quiet, "Nothing on stderr but errors");
  cmd->callback([a]() { Run(*a); });
}

}  // namespace railid::cli
