// SPDX-License-Identifier: MIT
#include "fit_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common_flags.h"
#include "fit_options.h"
#include "output.h"
#include "progress.h"
#include "railid/core/error.h"
#include "railid/identification/fit.h"
#include "railid/io/atomic_file.h"
#include "railid/io/dataset_json.h"
#include "railid/io/fit_json.h"
#include "railid/workflows/fit_input.h"

namespace railid::cli {
namespace {

struct FitCommandOptions {
  std::string dataset_path;
  FitArguments fit;
  std::string out_path;
  std::string plot_dir;
  bool verbose = false;
  bool quiet = false;
  bool strict = false;
};

// The flags that rerun the fit with the registration free, when the
// misregistration test fired.
std::string RegistrationHint(const FitSummary& s) {
  const RegistrationSearch& r = s.quality.registration;
  if (!s.quality.registration_checked || !r.significant) return "";
  std::string names;
  for (const FreeParameter& f : s.free) names += f.name + ",";
  if (FindFree(s.free, kProfileOffsetName) < 0)
    names += std::string(kProfileOffsetName) + ",";
  if (FindFree(s.free, "v") < 0 &&
      std::abs(r.speed - s.params.v) >= 0.5 * r.speed_step)
    names += "v,";
  names.pop_back();
  return "rerun with --free " + names;
}

// The fit's report on stderr: "identify fit: " before each line that is not
// a detail line (those start with a blank).
void PrintReport(const std::string& report) {
  std::size_t begin = 0;
  while (begin < report.size()) {
    const std::size_t end = report.find('\n', begin);
    const std::string line = report.substr(begin, end - begin);
    std::fprintf(stderr,
                 "%s%s\n",
                 line.rfind(' ', 0) == 0 ? "" : "identify fit: ",
                 line.c_str());
    if (end == std::string::npos) break;
    begin = end + 1;
  }
}

void RunFit(const FitCommandOptions& a) {
  CheckOutputPath(a.out_path, {a.dataset_path});
  FitOptions o = ToFitOptions(a.fit);
  ProgressLine progress("identify fit", a.quiet, a.verbose);
  if (progress.enabled()) {
    o.progress = [&progress](const std::string& line) {
      if (line.rfind("note: ", 0) == 0) {
        progress.Note(line);
      } else {
        progress.Update(line, /*event=*/true);
      }
    };
  }
  const Dataset dataset =
      WithFitFlags([&] { return LoadFitDataset(a.dataset_path, a.fit.start); });
  // Before the first line on stderr.
  WithFitFlags([&] { return CheckFitInputs(dataset, o); });
  if (!a.quiet) {
    std::fprintf(
        stderr,
        "identify fit: %s: %zu samples per wheel at %g Hz, v = %g m/s\n",
        a.dataset_path.c_str(),
        dataset.record.size(),
        dataset.record.sample_rate,
        dataset.params.v);
  }
  const FitSummary s = WithFitFlags([&] { return Fit(dataset, o); });
  progress.Finish();
  // Even with -q: the estimate rests on a model outside its validity (the
  // same sentence is a note of the result).
  if (s.quality.min_contact.force < 0.0) {
    for (const std::string& note : s.notes) {
      if (note.find("is tensile") != std::string::npos)
        std::cerr << "identify fit: warning: " << note << "\n";
    }
  }
  if (!a.plot_dir.empty()) std::filesystem::create_directories(a.plot_dir);
  const nlohmann::ordered_json result = FitSummaryToJson(s, dataset);
  WriteResult(result.dump(2) + "\n", a.out_path);
  if (!a.quiet) {
    PrintReport(s.BriefReport());
    const std::string hint = RegistrationHint(s);
    if (!hint.empty())
      std::fprintf(stderr, "identify fit: hint: %s\n", hint.c_str());
  }
  if (!a.plot_dir.empty()) {
    const std::string result_path = a.plot_dir + "/fit.json";
    WriteFileAtomically(result_path, result.dump(2) + "\n");
    WriteFileAtomically(a.plot_dir + "/model.json",
                        FitModelToJson(s, dataset).dump() + "\n");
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
  if (a.strict && s.assessment.verdict == FitVerdict::kNotExplained) {
    throw ResultRejected(
        "fit: the model does not explain the record (verdict \"not "
        "explained\", --strict); the result was written with that verdict");
  }
}

}  // namespace

void AddFitCommand(CLI::App& app) {
  auto a = std::make_shared<FitCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fit",
      "Fit track and contact parameters to a force record (railid-dataset/1 "
      "in, railid-fit/1 out)");
  cmd->add_option("dataset", a->dataset_path, "Dataset file (JSON)")
      ->required()
      ->type_name("DATASET");
  AddFitArguments(*cmd, a->fit);
  cmd->add_option("--out", a->out_path, "Write the result to FILE (atomically)")
      ->type_name("FILE");
  cmd->add_option("--plot", a->plot_dir, "Write fit.json and PNG plots to DIR")
      ->type_name("DIR");
  AddQuietVerboseFlags(cmd, &a->quiet, &a->verbose);
  cmd->add_flag("--strict",
                a->strict,
                "Exit with code 4 when the verdict is \"not explained\" (the "
                "result is still written)");
  cmd->callback([a]() { RunFit(*a); });
}

}  // namespace railid::cli
