// SPDX-License-Identifier: MIT
#include "common_flags.h"

#include <CLI/CLI.hpp>

#include "output.h"

namespace railid::cli {

void AddQuietFlag(CLI::App* cmd, bool* quiet) {
  cmd->add_flag("-q,--quiet",
                *quiet,
                "Nothing on stderr but errors and warnings about the model's "
                "validity");
}

void AddQuietVerboseFlags(CLI::App* cmd, bool* quiet, bool* verbose) {
  AddQuietFlag(cmd, quiet);
  cmd->add_flag("-v,--verbose",
                *verbose,
                "Every progress line (default: one line every few seconds, "
                "also when stderr is not a terminal)");
}

void AddSpeedOption(CLI::App* cmd, std::vector<double>* speed) {
  cmd->add_option(
         "--v", *speed, "Speed [m/s] (overrides the parameter set's v)")
      ->expected(1);
}

Parameters<double> WithSpeed(Parameters<double> p,
                             const std::vector<double>& speed) {
  if (speed.empty()) return p;
  RequireInRange(speed[0], 0.0, 1e4, "--v", "a speed in (0, 1e4) m/s");
  p.v = speed[0];
  return p;
}

}  // namespace railid::cli
