// SPDX-License-Identifier: MIT
#include "tune_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "common_flags.h"
#include "output.h"
#include "progress.h"
#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/design/tune.h"
#include "railid/io/atomic_file.h"
#include "railid/io/design_json.h"
#include "railid/io/study_json.h"

namespace railid::cli {
namespace {

struct TuneCommandOptions {
  std::string study_path;
  std::string out_path;
  std::string plot_dir;
  bool verbose = false;
  bool quiet = false;
};

void RunTune(const TuneCommandOptions& o) {
  CheckOutputPath(o.out_path, {o.study_path});
  const Study study = LoadStudyFile(o.study_path);
  TuneOptions options;
  ProgressLine progress("identify tune", o.quiet, o.verbose);
  if (progress.enabled()) {
    options.progress = [&progress](int done, int total, double best, bool ok) {
      char line[160];
      std::snprintf(line,
                    sizeof line,
                    "%d/%d evaluations, best objective %.6g%s, %s so far",
                    done,
                    total,
                    best,
                    ok ? "" : " (no feasible point yet)",
                    FormatDuration(progress.Elapsed()).c_str());
      progress.Update(line);
    };
  }
  const TuneSummary s = Tune(study, options);
  progress.Finish();
  const std::string text = TuneSummaryToJson(study, s).dump(1) + "\n";
  WriteResult(text, o.out_path);
  if (!o.quiet)
    std::fprintf(stderr, "identify tune: %s", s.BriefReport(study).c_str());
  if (!o.plot_dir.empty()) {
    PlotStudyResult(o.plot_dir, "tune", text);
    if (!o.quiet)
      std::fprintf(stderr, "identify tune: plots in %s\n", o.plot_dir.c_str());
  }
  if (s.stopped_by_error) {
    throw InternalError("the search stopped on an evaluation error: " +
                        s.Termination() + " (the result so far was written)");
  }
}

}  // namespace

void PlotStudyResult(const std::string& plot_dir,
                     const std::string& name,
                     const std::string& result_text) {
  std::filesystem::create_directories(plot_dir);
  const std::string result_path = plot_dir + "/" + name + ".json";
  WriteFileAtomically(result_path, result_text);
  const std::string command = std::string("/usr/bin/python3 ") +
                              RAILID_TOOLS_DIR + "/plot_study.py '" +
                              result_path + "' --out '" + plot_dir + "'";
  if (std::system(command.c_str()) != 0) {
    throw InputError("",
                     "--plot",
                     "tools/plot_study.py failed to draw into " + plot_dir +
                         " (matplotlib from /usr/bin/python3 is needed)");
  }
}

void AddTuneCommand(CLI::App& app) {
  auto o = std::make_shared<TuneCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tune",
      "Optimise suspension parameters of a design study with NLopt "
      "(railid-study/1 in, railid-tune/1 out)");
  cmd->add_option("study", o->study_path, "Study file (JSON)")
      ->required()
      ->type_name("STUDY");
  cmd->add_option("--out", o->out_path, "Write the result to FILE (atomically)")
      ->type_name("FILE");
  cmd->add_option("--plot",
                  o->plot_dir,
                  "Write tune.json and PNG plots (convergence) to DIR")
      ->type_name("DIR");
  AddQuietVerboseFlags(cmd, &o->quiet, &o->verbose);
  cmd->callback([o]() { RunTune(*o); });
}

}  // namespace railid::cli
