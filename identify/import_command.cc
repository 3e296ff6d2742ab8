// SPDX-License-Identifier: MIT
#include "import_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fit_options.h"
#include "option_names.h"
#include "output.h"
#include "railid/core/error.h"
#include "railid/core/names.h"
#include "railid/coupled/plausibility.h"
#include "railid/io/csv_import.h"
#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"

namespace railid::cli {
namespace {

struct ImportCommandOptions {
  std::string forces_path;
  std::string params_path;
  std::string irregularity_path;
  double rate = 0.0;
  double x0 = 0.0;
  std::string description;
  std::string out_path;
  std::string interpolation = "linear";
  std::string delimiter = "auto";
  std::string decimal = "auto";
  std::vector<std::string> columns;
  std::string force_unit = "N";
  std::string time_unit = "s";
  std::string position_unit = "m";
  std::string irregularity_unit = "m";
  bool no_check = false;
  bool quiet = false;
};

// The flag of each library field that names an error.
const FieldFlags kImportFlags = {{"sample_rate", "--rate"},
                                 {"x0", "--x0"},
                                 {"delimiter", "--delimiter"},
                                 {"columns", "--columns"},
                                 {"force_unit", "--force-unit"},
                                 {"time_unit", "--time-unit"},
                                 {"position_unit", "--position-unit"},
                                 {"irregularity_unit", "--irregularity-unit"}};

template <typename F>
auto WithImportFlags(F&& f) -> decltype(f()) {
  return CallWithFlags(kImportFlags, std::forward<F>(f));
}

// One of `units` (name, SI value of one), else an InputError at `flag`.
CsvUnit Unit(const std::string& name,
             const std::vector<CsvUnit>& units,
             const std::string& flag) {
  std::string list;
  for (const CsvUnit& u : units) {
    if (u.name == name) return u;
    list += (list.empty() ? "" : ", ") + u.name;
  }
  throw InputError("", flag, "\"" + name + "\": expected one of " + list);
}

CsvImportOptions ToCsvOptions(const ImportCommandOptions& a) {
  CsvImportOptions o;
  if (a.delimiter == ",") {
    o.dialect.delimiter = ',';
  } else if (a.delimiter == ";") {
    o.dialect.delimiter = ';';
  } else if (a.delimiter == "tab" || a.delimiter == "\t") {
    o.dialect.delimiter = '\t';
  } else if (a.delimiter == "|") {
    o.dialect.delimiter = '|';
  } else if (a.delimiter == "space") {
    o.dialect.delimiter = kBlankSeparator;
  } else if (a.delimiter != "auto") {
    throw InputError("",
                     "--delimiter",
                     "\"" + a.delimiter +
                         "\": expected auto, ',', ';', tab, '|' or space "
                         "(runs of blanks)");
  }
  if (a.decimal == "point") {
    o.dialect.decimal = DecimalMark::kPoint;
  } else if (a.decimal == "comma") {
    o.dialect.decimal = DecimalMark::kComma;
  } else if (a.decimal != "auto") {
    throw InputError("",
                     "--decimal",
                     "\"" + a.decimal + "\": expected auto, point or comma");
  }
  const std::vector<std::string> roles = {
      "t", "F1", "F2", "F3", "F4", "x", "r"};
  for (const std::string& item : a.columns) {
    const std::size_t eq = item.find('=');
    const std::string role = item.substr(0, eq);
    if (eq == std::string::npos || eq + 1 == item.size() ||
        std::find(roles.begin(), roles.end(), role) == roles.end()) {
      const std::string closest = ClosestName(role, roles);
      throw InputError(
          "",
          "--columns",
          "\"" + item +
              "\": expected ROLE=NAME with ROLE one of t, F1, "
              "F2, F3, F4 (forces) or x, r (irregularity) and "
              "NAME a header name or a column number" +
              (closest.empty() ? std::string()
                               : "; did you mean " + closest + "?"));
    }
    o.dialect.columns.push_back({role, item.substr(eq + 1)});
  }
  o.force_unit = Unit(a.force_unit, {{"N", 1.0}, {"kN", 1e3}}, "--force-unit");
  o.time_unit = Unit(a.time_unit, {{"s", 1.0}, {"ms", 1e-3}}, "--time-unit");
  o.position_unit =
      Unit(a.position_unit, {{"m", 1.0}, {"mm", 1e-3}}, "--position-unit");
  o.irregularity_unit = Unit(a.irregularity_unit,
                             {{"m", 1.0}, {"mm", 1e-3}, {"um", 1e-6}},
                             "--irregularity-unit");
  o.allow_missing_forces = true;
  return o;
}

// What was read beyond a plain comma-separated SI file, for stderr ("" when
// nothing: today's files print what they always did).
std::string Dialect(char delimiter, bool decimal_comma, std::size_t ignored) {
  std::string s;
  if (delimiter != ',') s += ", separator " + DescribeCsvDelimiter(delimiter);
  if (decimal_comma) s += ", decimal comma";
  if (ignored > 0)
    s += ", " + std::to_string(ignored) +
         (ignored == 1 ? " column ignored" : " columns ignored");
  return s;
}

// The flag that would cure a plausibility finding of the forces / profile.
std::string Cure(const PlausibilityFinding& f, const ImportCommandOptions& a) {
  switch (f.problem) {
    case PlausibilityProblem::kForcesInKiloNewtons:
      return " (import with --force-unit kN)";
    case PlausibilityProblem::kForcesThousandTooLarge:
      return a.force_unit == "kN" ? " (the file looks to be in N: drop "
                                    "--force-unit kN)"
                                  : "";
    case PlausibilityProblem::kIrregularityInMillimetres:
      return a.irregularity_unit == "m"
                 ? " (import with --irregularity-unit mm)"
             : a.irregularity_unit == "um"
                 ? " (the file looks to be in m, not um)"
                 : "";
    case PlausibilityProblem::kIrregularityInMicrometres:
      return " (import with --irregularity-unit um)";
    case PlausibilityProblem::kIrregularityThousandTooSmall:
      return a.irregularity_unit != "m"
                 ? " (the file looks to be in m: drop --irregularity-unit " +
                       a.irregularity_unit + ")"
                 : "";
    default:
      return "";
  }
}

void RunImport(const ImportCommandOptions& a) {
  std::vector<std::string> inputs = {a.forces_path, a.params_path};
  if (!a.irregularity_path.empty()) inputs.push_back(a.irregularity_path);
  CheckOutputPath(a.out_path, inputs);
  const CsvImportOptions csv = ToCsvOptions(a);
  Dataset d;
  d.params = LoadParametersFile(a.params_path);
  const ForceCsv forces = WithImportFlags(
      [&] { return LoadForceCsv(a.forces_path, a.rate, a.x0, "--rate", csv); });
  d.record = forces.record;
  if (a.interpolation != "linear" && a.interpolation != "bandlimited") {
    throw InputError("",
                     "--interpolation",
                     "\"" + a.interpolation +
                         "\": expected \"linear\" (piecewise linear between "
                         "the profile's points) or \"bandlimited\" (an "
                         "anti-alias filtered, sampled profile)");
  }
  ProfileGridCsv grid;
  if (!a.irregularity_path.empty()) {
    grid = WithImportFlags(
        [&] { return LoadProfileGridCsvWith(a.irregularity_path, csv); });
    d.irregularity = grid.profile;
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
  if (!a.no_check) {
    if (const auto f = FindImplausibility(d)) {
      const bool forces_part = f->where.rfind("/record", 0) == 0;
      throw InputError(forces_part ? a.forces_path : a.irregularity_path,
                       "",
                       f->message + Cure(*f, a) + " [parameters: " +
                           a.params_path + "; --no-check imports anyway]");
    }
  }
  d.description = a.description;
  if (d.description.empty()) {
    d.description =
        "Imported (identify import) from " + a.forces_path + " with " +
        a.params_path +
        (a.irregularity_path.empty() ? std::string()
                                     : " and " + a.irregularity_path);
  }
  if (a.no_check) d.description += " (plausibility checks skipped: --no-check)";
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
    const std::string fd =
        Dialect(forces.delimiter, forces.decimal_comma, forces.ignored_columns);
    if (!fd.empty() || a.force_unit != "N" || a.time_unit != "s")
      std::fprintf(stderr,
                   "  forces read in %s%s%s%s\n",
                   a.force_unit.c_str(),
                   forces.has_time ? (", time in " + a.time_unit).c_str() : "",
                   fd.c_str(),
                   a.force_unit != "N" ? " (converted to N)" : "");
    const double period = 1.0 / d.record.sample_rate;
    if (forces.has_time && forces.max_time_deviation > 0.01 * period)
      std::fprintf(stderr,
                   "  time stamps accepted as uniform to 1 %% of a sample "
                   "period (%.3g s) beyond their printed precision (+-%.3g "
                   "s); largest deviation %.3g s\n",
                   period,
                   forces.time_half_quantum,
                   forces.max_time_deviation);
    if (forces.missing_samples > 0)
      std::fprintf(stderr,
                   "identify import: note: %zu missing force samples (empty "
                   "or NaN; first on line %zu of %s) written as null: "
                   "`identify profile` marks their windows as bad data; fit, "
                   "batch and the plot scripts refuse the dataset\n",
                   forces.missing_samples,
                   forces.first_missing_line,
                   a.forces_path.c_str());
    if (d.irregularity) {
      std::fprintf(stderr,
                   "  irregularity over [%.6g, %.6g] m, %zu points every "
                   "%.6g m, read %s\n",
                   d.irregularity->x_start,
                   d.irregularity->x_end(),
                   d.irregularity->values.size(),
                   d.irregularity->dx,
                   ProfileInterpolationName(d.irregularity->interpolation));
      const std::string gd =
          Dialect(grid.delimiter, grid.decimal_comma, grid.ignored_columns);
      if (!gd.empty() || a.position_unit != "m" || a.irregularity_unit != "m")
        std::fprintf(stderr,
                     "  irregularity read with x in %s, r in %s%s\n",
                     a.position_unit.c_str(),
                     a.irregularity_unit.c_str(),
                     gd.c_str());
      if (grid.rounding_allowed)
        std::fprintf(stderr,
                     "  positions accepted as a uniform grid to 1e-9 of the "
                     "step beyond their printed precision (+-%.3g m); largest "
                     "step deviation %.3g m; dx = %.10g m\n",
                     grid.position_half_quantum,
                     grid.max_step_deviation,
                     d.irregularity->dx);
    } else {
      std::fprintf(stderr,
                   "identify import: note: %s\n",
                   DescribeDatasetCapabilities(d).c_str());
    }
    if (a.no_check)
      std::fprintf(stderr,
                   "identify import: note: plausibility checks skipped "
                   "(--no-check)\n");
  }
  WriteResult(text, a.out_path);
}

}  // namespace

void AddImportCommand(CLI::App& app) {
  auto a = std::make_shared<ImportCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "import",
      "Measured forces (CSV) + a parameter set (+ a measured irregularity "
      "grid, CSV) into a railid-dataset/1 file (docs/import.md)");
  cmd->add_option("--forces",
                  a->forces_path,
                  "Force CSV: [t,] F1, F2, F3, F4 (wheel 1 leading, "
                  "compression +), header row, '#' comments; empty or NaN "
                  "cells are missing samples")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--params", a->params_path, "Parameter-set file (JSON)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--irregularity",
                  a->irregularity_path,
                  "Irregularity CSV: x, r (down +) on a uniform grid "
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
  cmd->add_option("--delimiter",
                  a->delimiter,
                  "Field separator: auto, ',', ';', tab, '|' or space")
      ->capture_default_str();
  cmd->add_option("--decimal",
                  a->decimal,
                  "Decimal mark: auto (comma when the separator is not ','), "
                  "point or comma")
      ->capture_default_str();
  cmd->add_option("--columns",
                  a->columns,
                  "Columns by role: t=NAME,F1=NAME,...,x=NAME,r=NAME (header "
                  "names or 1-based numbers; other columns ignored)")
      ->delimiter(',')
      ->type_name("ROLE=NAME");
  cmd->add_option("--force-unit", a->force_unit, "Unit of the forces: N, kN")
      ->capture_default_str();
  cmd->add_option("--time-unit", a->time_unit, "Unit of the time column: s, ms")
      ->capture_default_str();
  cmd->add_option("--position-unit",
                  a->position_unit,
                  "Unit of the irregularity's positions x: m, mm")
      ->capture_default_str();
  cmd->add_option("--irregularity-unit",
                  a->irregularity_unit,
                  "Unit of the irregularity r: m, mm, um")
      ->capture_default_str();
  AddNoCheckFlag(*cmd, a->no_check);
  cmd->add_option("--description", a->description, "Dataset description");
  cmd->add_option("--out",
                  a->out_path,
                  "Write the dataset to FILE (atomically) instead of stdout")
      ->type_name("FILE");
  cmd->add_flag("-q,--quiet", a->quiet, "Nothing on stderr but errors");
  cmd->callback([a]() { RunImport(*a); });
}

}  // namespace railid::cli
