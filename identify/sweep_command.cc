// SPDX-License-Identifier: MIT
#include "sweep_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common_flags.h"
#include "option_names.h"
#include "output.h"
#include "progress.h"
#include "railid/core/error.h"
#include "railid/design/sweep.h"
#include "railid/io/design_json.h"
#include "railid/io/study_json.h"
#include "tune_command.h"

namespace railid::cli {
namespace {

struct SweepCommandOptions {
  std::string study_path;
  std::vector<std::string> grid;
  int threads = 1;
  std::string out_path;
  std::string plot_dir;
  bool verbose = false;
  bool quiet = false;
};

// "primary_k=20" -> {"primary_k", 20}.
SweepAxis ParseAxis(const std::string& text) {
  const std::size_t eq = text.find('=');
  SweepAxis axis;
  try {
    std::size_t used = 0;
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("");
    const std::string n = text.substr(eq + 1);
    axis.points = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("");
  } catch (const std::logic_error&) {
    throw InputError(
        "",
        "--grid",
        "\"" + text + "\": expected VARIABLE=POINTS, e.g. primary_k=20");
  }
  axis.variable = text.substr(0, eq);
  return axis;
}

// The library names a bad option by its SweepOptions field.
const FieldFlags kFieldFlags = {{"axes", "--grid"}, {"threads", "-j"}};

void RunSweep(const SweepCommandOptions& o) {
  CheckOutputPath(o.out_path, {o.study_path});
  SweepOptions options;
  options.threads = o.threads;
  try {
    options.Validate();  // before the study is read, as the flags are
  } catch (const InputError& e) {
    throw WithFlags(e, kFieldFlags);
  }
  for (const std::string& g : o.grid) options.axes.push_back(ParseAxis(g));
  const Study study = LoadStudyFile(o.study_path);
  ProgressLine progress("identify sweep", o.quiet, o.verbose);
  if (progress.enabled()) {
    options.progress = [&progress](int done, int total) {
      progress.Update(std::to_string(done) + "/" + std::to_string(total) +
                      " points, " + FormatDuration(progress.Elapsed()) +
                      " so far");
    };
  }
  SweepSummary s;
  try {
    s = Sweep(study, options);
  } catch (const InputError& e) {
    throw WithFlags(e, kFieldFlags);
  }
  progress.Finish();
  const std::string text = SweepSummaryToJson(study, s).dump(1) + "\n";
  WriteResult(text, o.out_path);
  if (!o.quiet)
    std::fprintf(stderr, "identify sweep: %s", s.BriefReport(study).c_str());
  if (!o.plot_dir.empty()) {
    PlotStudyResult(o.plot_dir, "sweep", text);
    if (!o.quiet)
      std::fprintf(stderr, "identify sweep: plots in %s\n", o.plot_dir.c_str());
  }
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Every quantity of a design study on a grid of its variables "
      "(railid-study/1 in, railid-sweep/1 out)");
  cmd->add_option("study", o->study_path, "Study file (JSON)")
      ->required()
      ->type_name("STUDY");
  cmd->add_option("--grid",
                  o->grid,
                  "One or two axes VARIABLE=POINTS, e.g. primary_k=20 "
                  "secondary_k=20")
      ->required()
      ->expected(1, 2);
  cmd->add_option("-j,--threads", o->threads, "Worker threads (default 1)");
  cmd->add_option("--out", o->out_path, "Write the result to FILE (atomically)")
      ->type_name("FILE");
  cmd->add_option("--plot",
                  o->plot_dir,
                  "Write sweep.json and contour maps (PNG) to DIR")
      ->type_name("DIR");
  AddQuietVerboseFlags(cmd, &o->quiet, &o->verbose);
  cmd->callback([o]() { RunSweep(*o); });
}

}  // namespace railid::cli
