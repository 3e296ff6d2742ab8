// SPDX-License-Identifier: MIT
#include "import_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "option_names.h"
#include "output.h"
#include "railid/core/error.h"
#include "railid/io/csv_import.h"
#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"

namespace railid::cli {
namespace {

struct Options {
  std::string forces_path;
  std::string params_path;
  std::string irregularity_path;
  double rate = 0.0;
  double x0 = 0.0;
  std::string description;
  std::string out_path;
  std::string interpolation = "linear";
  bool quiet = false;
};

// The flag of each LoadForceCsv argument that names an error.
const FieldFlags kImportFlags = {{"sample_rate", "--rate"}, {"x0", "--x0"}};

void Run(const Options& a) {
  std::vector<std::string> inputs = {a.forces_path, a.params_path};
  if (!a.irregularity_path.empty()) inputs.push_back(a.irregularity_path);
  CheckOutputPath(a.out_path, inputs);
  Dataset d;
  d.params = LoadParametersFile(a.params_path);
  ForceCsv forces;
  try {
    forces = LoadForceCsv(a.forces_path, a.rate, a.x0, "--rate");
  } catch (const InputError& e) {
    throw WithFlags(e, kImportFlags);
  }
  d.record = forces.record;
  if (a.interpolation != "linear" && a.interpolation != "bandlimited") {
    throw InputError("",
                     "--interpolation",
                     "\"" + a.interpolation +
                         "\": expected \"linear\" (piecewise linear between "
                         "the profile's points) or \"bandlimited\" (an "
                         "anti-alias filtered, sampled profile)");
  }
  if (!a.irregularity_path.empty()) {
    d.irregularity = LoadProfileGridCsv(a.irregularity_path);
    if (a.interpolation == "bandlimited")
      d.irregularity->interpolation = ProfileInterpolation::kBandLimited;
    // The loader's coverage rule, reported against the CSV and the options
    // that place the record on it.
    d.file = a.irregularity_path;
    try {
      RequireIrregularityCoverage(
          d, 0.0, "the force record of " + a.forces_path);
    } catch (const InputError& e) {
      throw InputError(a.irregularity_path,
                       "",
                       e.detail() + " (x0 = --x0, v from " + a.params_path +
                           ", t = n / --rate)");
    }
    d.file.clear();
  }
  d.description = a.description;
  if (d.description.empty()) {
    d.description =
        "Imported (identify import) from " + a.forces_path + " with " +
        a.params_path +
        (a.irregularity_path.empty() ? std::string()
                                     : " and " + a.irregularity_path);
  }
  const std::string text = DatasetToJson(d).dump() + "\n";
  if (!a.quiet) {
    std::fprintf(stderr,
                 "identify import: %zu samples per wheel at %g Hz (%g s)%s, "
                 "carbody centre from x0 = %.6g m at v = %g m/s\n",
                 d.record.size(),
                 d.record.sample_rate,
                 d.record.duration(),
                 forces.has_time ? ", time column checked and dropped" : "",
                 d.record.x0,
                 d.params.v);
    if (d.irregularity) {
      std::fprintf(stderr,
                   "  irregularity over [%.6g, %.6g] m, %zu points every "
                   "%.6g m, read %s\n",
                   d.irregularity->x_start,
                   d.irregularity->x_end(),
                   d.irregularity->values.size(),
                   d.irregularity->dx,
                   ProfileInterpolationName(d.irregularity->interpolation));
    } else {
      std::fprintf(stderr,
                   "identify import: note: %s\n",
                   DescribeDatasetCapabilities(d).c_str());
    }
  }
  WriteResult(text, a.out_path);
}

}  // namespace

void AddImportCommand(CLI::App& app) {
  auto a = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "import",
      "Measured forces (CSV) + a parameter set (+ a measured irregularity "
      "grid, CSV) into a railid-dataset/1 file");
  cmd->add_option("--forces",
                  a->forces_path,
                  "Force CSV: [t [s],] F1, F2, F3, F4 [N] (wheel 1 leading, "
                  "compression +), header row, '#' comments")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--params", a->params_path, "Parameter-set file (JSON)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--irregularity",
                  a->irregularity_path,
                  "Irregularity CSV: x [m], r [m] (down +) on a uniform grid "
                  "covering the wheel positions")
      ->type_name("FILE");
  cmd->add_option("--interpolation",
                  a->interpolation,
                  "How the irregularity is read between its points: linear, "
                  "or bandlimited (an anti-alias filtered, sampled profile; "
                  "docs/dataset-format.md)")
      ->capture_default_str();
  cmd->add_option("--rate", a->rate, "Sample rate of the forces [Hz]")
      ->required()
      ->type_name("FS");
  cmd->add_option(
         "--x0", a->x0, "Carbody-centre position at the first sample [m]")
      ->required()
      ->type_name("X");
  cmd->add_option("--description", a->description, "Dataset description");
  cmd->add_option("--out",
                  a->out_path,
                  "Write the dataset to FILE (atomically) instead of stdout")
      ->type_name("FILE");
  cmd->add_flag("-q,--quiet", a->quiet, "Nothing on stderr but errors");
  cmd->callback([a]() { Run(*a); });
}

}  // namespace railid::cli
