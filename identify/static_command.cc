// SPDX-License-Identifier: MIT
#include "static_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <ostream>
#include <string>

#include "common_flags.h"
#include "output.h"
#include "railid/core/error.h"
#include "railid/coupled/static_solution.h"
#include "railid/io/atomic_file.h"
#include "railid/io/params_json.h"
#include "railid/io/static_json.h"
#include "railid/params/parameters.h"

namespace railid::cli {
namespace {

std::string Format(const char* format, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

// Per-wheelset table for a quick plausibility check by eye; the JSON is the
// result, this is only a view of it.
void PrintSummary(std::ostream& out,
                  const StaticOptions& options,
                  const Parameters<double>& p,
                  const StaticSolution<double>& sol) {
  const DerivedQuantities<double> d = Derive(p);
  out << "identify static: " << options.params_path
      << ", v = " << Format("%g", p.v)
      << " m/s (v/v_cr = " << Format("%.3g", d.alpha) << ")\n";
  out << "  wheelset  contact force [kN]  rail deflection [mm]\n";
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    sum += sol.contact_force[i];
    out << "  " << Format("%8.0f", i + 1.0)
        << Format("%20.3f", sol.contact_force[i] / 1e3)
        << Format("%22.4f", sol.rail_deflection[i] * 1e3) << "\n";
  }
  const double relative = std::abs(sum - d.total_weight) / d.total_weight;
  out << "  total weight " << Format("%.3f", d.total_weight / 1e3)
      << " kN, sum of contact forces " << Format("%.3f", sum / 1e3)
      << " kN (relative difference " << Format("%.1e", relative) << ")\n";
  if (!options.out_path.empty()) {
    out << "  written to " << options.out_path << "\n";
  }
}

}  // namespace

void AddStaticCommand(CLI::App& app) {
  auto options = std::make_shared<StaticOptions>();
  CLI::App* cmd = app.add_subcommand(
      "static",
      "Static solution of a parameter set: contact forces, rail deflections "
      "and displacements under the vehicle's own weight (railid-static/1 "
      "JSON)");
  cmd->add_option("--params",
                  options->params_path,
                  "Parameter-set file (JSON), e.g. "
                  "datasets/params/manchester_ballasted.json")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--out",
                  options->out_path,
                  "Write the JSON to FILE (replaced atomically) instead of "
                  "stdout")
      ->type_name("FILE");
  AddQuietFlag(cmd, &options->quiet);
  AddSpeedOption(cmd, &options->speed);
  cmd->callback([options]() { RunStatic(*options); });
}

void RunStatic(const StaticOptions& options) {
  CheckOutputPath(options.out_path, {options.params_path});
  const Parameters<double> p =
      WithSpeed(LoadParametersFile(options.params_path), options.speed);
  RequireWinklerFoundation(p.track, "static solution", options.params_path);
  CheckStaticSolvable(p, options.params_path);
  const StaticSolution<double> sol = SolveStaticPaper(p);
  const std::string text = StaticSolutionToJson(sol, p).dump(2) + "\n";
  WriteResult(text, options.out_path);
  if (!options.quiet) PrintSummary(std::cerr, options, p, sol);
}

}  // namespace railid::cli
