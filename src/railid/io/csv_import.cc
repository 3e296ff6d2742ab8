// SPDX-License-Identifier: MIT
// Force records and irregularity grids from CSV (io/csv_import.h).
#include "railid/io/csv_import.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/core/names.h"
#include "railid/io/csv_rows.h"

namespace railid {
namespace {

constexpr std::size_t kAbsent = std::numeric_limits<std::size_t>::max();

std::string Columns(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " column" : " columns");
}

std::string ReadWholeFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path,
                     "",
                     std::string("cannot open the file: ") +
                         std::strerror(errno) + " (expected " + what + ")");
  }
  std::string text((std::istreambuf_iterator<char>(in)),
                   std::istreambuf_iterator<char>());
  if (in.bad()) {
    throw InputError(
        path, "", std::string("cannot read the file: ") + std::strerror(errno));
  }
  return text;
}

// "t", "time", "t [s]", "Time (s)", "time_s", "Time [ms]" -> true.
bool IsTimeName(std::string name) {
  name = AsciiLower(name);
  for (const char* suffix :
       {"[s]", "(s)", "_s", "/s", "[ms]", "(ms)", "_ms", "/ms"}) {
    const std::string s = suffix;
    if (name.size() > s.size() &&
        name.compare(name.size() - s.size(), s.size(), s) == 0) {
      name = TrimBlanks(name.substr(0, name.size() - s.size()));
      break;
    }
  }
  return name == "t" || name == "time";
}

// All rows must have the table's column count.
void RequireColumns(const CsvTable& table,
                    std::size_t columns,
                    const std::string& file,
                    const std::string& layout) {
  const CsvRow& first = table.has_header ? table.header : table.rows.front();
  const std::string origin =
      table.has_header ? "the header on line " : "the first row, line ";
  for (const CsvRow& row : table.rows) {
    if (row.fields.size() != columns) {
      throw InputError(file,
                       CsvLineWhere(row.line),
                       "found " + Columns(row.fields.size()) + ": expected " +
                           std::to_string(columns) + " as in " + origin +
                           std::to_string(first.line) + " (" + layout + ")");
    }
  }
}

void RequireRows(const CsvTable& table,
                 const std::string& file,
                 const std::string& layout) {
  if (table.rows.size() < 2) {
    throw InputError(file,
                     "",
                     "found " + std::to_string(table.rows.size()) +
                         (table.rows.size() == 1 ? " data row" : " data rows") +
                         ": expected at least 2 rows " + layout);
  }
}

// A unit stated in the header of `column` that contradicts `unit`: an
// InputError at `option` (the caller names its flag) naming the cell.
void CheckHeaderUnit(const CsvTable& table,
                     std::size_t column,
                     const CsvUnit& unit,
                     const std::vector<std::string>& known,
                     const std::string& option,
                     const std::string& file) {
  if (!table.has_header) return;
  const std::string& name = table.header.fields[column];
  std::string stated = HeaderUnit(name);
  if (stated == "\xC2\xB5m") stated = "um";  // µm
  const auto it =
      std::find_if(known.begin(), known.end(), [&](const std::string& k) {
        return AsciiLower(k) == stated;
      });
  if (it == known.end() || AsciiLower(*it) == AsciiLower(unit.name)) return;
  stated = *it;
  throw InputError("",
                   option,
                   file + ": " + CsvCellWhere(table.header.line, column + 1) +
                       ": the header " + Quoted(name) + " states " + stated +
                       " but the column is read in " + unit.name +
                       ": expected the unit declared as " + stated);
}

// The shortest decimal (fewest significant digits) within `relative` of x.
double ShortestNear(double x, double relative) {
  for (int digits = 1; digits <= 17; ++digits) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, x);
    const double candidate = std::strtod(buffer, nullptr);
    if (std::abs(candidate - x) <= relative * std::abs(x)) return candidate;
  }
  return x;
}

constexpr char kForceLayout[] =
    "4 comma-separated force columns F1, F2, F3, F4 in N, or 5 with a "
    "leading time column t in s";
constexpr char kProfileLayout[] = "x [m], r [m]";
constexpr char kProfileGaps[] =
    " (an irregularity profile cannot have gaps: every command reads r on "
    "the whole grid; fill or cut the profile)";

// The entries of the explicit column mapping that name one of `roles`;
// true when there is one.
bool Mapped(const std::vector<std::string>& roles,
            const CsvImportOptions& options,
            std::vector<std::pair<std::string, std::string>>* mapping) {
  for (const auto& [role, name] : options.dialect.columns)
    if (std::find(roles.begin(), roles.end(), role) != roles.end())
      mapping->push_back({role, name});
  return !mapping->empty();
}

}  // namespace

void CsvImportOptions::Validate() const {
  const auto check = [](const CsvUnit& u, const char* field) {
    if (!(std::isfinite(u.scale) && u.scale > 0.0)) {
      throw InputError("",
                       field,
                       u.name + " = " + FormatNumber(u.scale) +
                           " SI units: expected a positive scale");
    }
  };
  check(force_unit, "force_unit");
  check(time_unit, "time_unit");
  check(position_unit, "position_unit");
  check(irregularity_unit, "irregularity_unit");
}

ForceCsv ParseForceCsv(const std::string& text,
                       const std::string& file,
                       double sample_rate,
                       double x0,
                       const std::string& sample_rate_name,
                       const CsvImportOptions& options) {
  options.Validate();
  if (!(std::isfinite(sample_rate) && sample_rate > 0.0)) {
    throw InputError("",
                     "sample_rate",
                     FormatNumber(sample_rate, 9) +
                         " is not a valid sample rate: expected a positive, "
                         "finite number in Hz");
  }
  if (!std::isfinite(x0)) {
    throw InputError("",
                     "x0",
                     FormatNumber(x0, 9) +
                         " is not a valid carbody-centre position at the "
                         "first sample: expected a finite number in m");
  }
  const CsvTable table = ReadCsvTable(text, options.dialect);
  const std::string layout = std::string("expected ") + kForceLayout;
  if (table.rows.empty()) {
    throw InputError(file,
                     "",
                     "found no data rows: expected at least 2 rows of " +
                         std::string(kForceLayout));
  }
  const CsvRow& first = table.has_header ? table.header : table.rows.front();
  const std::size_t columns = first.fields.size();
  const std::vector<std::string> roles = {"t", "F1", "F2", "F3", "F4"};
  std::vector<std::pair<std::string, std::string>> mapping;
  std::vector<std::size_t> at(5, kAbsent);
  const bool positional = columns == 4 || columns == 5;
  if (!positional && Mapped(roles, options, &mapping)) {
    at = ResolveCsvColumns(table, roles, mapping, at, file);
    for (int i = 1; i <= 4; ++i) {
      if (at[i] == kAbsent) {
        throw InputError("",
                         "columns",
                         file + ": " + "found " + Columns(columns) +
                             " but no column for F" + std::to_string(i) +
                             ": expected a column mapping of F1, F2, F3, F4 "
                             "(and t) to header names or column numbers");
      }
    }
  } else if (!positional) {
    throw InputError(file,
                     CsvLineWhere(first.line),
                     "found " + Columns(columns) +
                         (table.has_header ? " in the header" : "") + ": " +
                         layout + " (or a column mapping)");
  } else {
    if (table.has_header && columns == 4 && IsTimeName(first.fields[0])) {
      throw InputError(file,
                       CsvCellWhere(first.line, 1),
                       "the header names a time column " +
                           Quoted(first.fields[0]) +
                           " but only 3 force columns follow: " + layout);
    }
    const std::size_t offset = columns == 5 ? 1 : 0;
    if (offset == 1) at[0] = 0;
    for (std::size_t i = 0; i < 4; ++i) at[i + 1] = i + offset;
    if (Mapped(roles, options, &mapping))
      at = ResolveCsvColumns(table, roles, mapping, at, file);
  }
  RequireColumns(table, columns, file, kForceLayout);
  RequireRows(table, file, std::string("of ") + kForceLayout);

  ForceCsv out;
  out.delimiter = table.delimiter;
  out.decimal_comma = table.decimal_comma;
  out.has_time = at[0] != kAbsent;
  out.ignored_columns = columns - (out.has_time ? 5 : 4);
  out.record.sample_rate = sample_rate;
  out.record.x0 = x0;
  out.data_rows = table.rows.size();
  if (out.has_time)
    CheckHeaderUnit(
        table, at[0], options.time_unit, {"s", "ms"}, "time_unit", file);
  for (int i = 1; i <= 4; ++i)
    CheckHeaderUnit(
        table, at[i], options.force_unit, {"N", "kN"}, "force_unit", file);
  for (std::vector<double>& channel : out.record.contact_force) {
    channel.reserve(table.rows.size());
  }
  const double period = 1.0 / sample_rate;
  const double ts = options.time_unit.scale;
  const std::string& t_unit = options.time_unit.name;
  double q_first = 0.0;
  for (std::size_t n = 0; n < table.rows.size(); ++n) {
    const CsvRow& row = table.rows[n];
    if (out.has_time) {
      const std::string& field = row.fields[at[0]];
      const CsvNumber c =
          ReadRequiredCsvNumber(field,
                                table.decimal_comma,
                                file,
                                row.line,
                                at[0] + 1,
                                "time t",
                                t_unit,
                                " (the time column cannot have gaps)");
      const double t = c.value * ts;
      const double q = c.half_quantum * ts;
      out.time_half_quantum = std::max(out.time_half_quantum, q);
      if (n == 0) {
        out.t_first = t;
        q_first = q;
      } else {
        const double expected =
            out.t_first + static_cast<double>(n) / sample_rate;
        const double deviation = std::abs(t - expected);
        out.max_time_deviation = std::max(out.max_time_deviation, deviation);
        if (!(deviation <= kCsvTimeTolerance * period + q + q_first)) {
          throw InputError(
              file,
              CsvCellWhere(row.line, at[0] + 1),
              "t = " + Quoted(field) + " " + t_unit +
                  " is not the time of sample " + std::to_string(n) +
                  ", t_0 + " + std::to_string(n) + " / (" +
                  FormatNumber(sample_rate, 9) +
                  " Hz) = " + FormatNumber(expected / ts, 9) + " " + t_unit +
                  " (t_0 = " + FormatNumber(out.t_first / ts, 9) + " " +
                  t_unit + " on line " +
                  std::to_string(table.rows.front().line) +
                  "): expected uniform sampling at " + sample_rate_name + " " +
                  FormatNumber(sample_rate, 9) +
                  " Hz, to 1 % of a sample period beyond the stamps' printed "
                  "precision");
        }
      }
    }
    for (std::size_t i = 0; i < 4; ++i) {
      const std::size_t c = at[i + 1];
      const std::string what =
          "wheel " + std::to_string(i + 1) + " contact force";
      const CsvNumber x = ReadCsvNumber(row.fields[c],
                                        table.decimal_comma,
                                        file,
                                        row.line,
                                        c + 1,
                                        what,
                                        options.force_unit.name);
      if (x.missing) {
        if (!options.allow_missing_forces) {
          FailMissingCell(row.fields[c],
                          file,
                          row.line,
                          c + 1,
                          what,
                          options.force_unit.name,
                          "");
        }
        if (out.missing_samples++ == 0) out.first_missing_line = row.line;
      }
      out.record.contact_force[i].push_back(x.value * options.force_unit.scale);
    }
  }
  return out;
}

ForceCsv LoadForceCsv(const std::string& path,
                      double sample_rate,
                      double x0,
                      const std::string& sample_rate_name,
                      const CsvImportOptions& options) {
  return ParseForceCsv(
      ReadWholeFile(path, std::string("a force CSV: ") + kForceLayout),
      path,
      sample_rate,
      x0,
      sample_rate_name,
      options);
}

ProfileGridCsv ParseProfileGridCsvWith(const std::string& text,
                                       const std::string& file,
                                       const CsvImportOptions& options) {
  options.Validate();
  const CsvTable table = ReadCsvTable(text, options.dialect);
  if (table.rows.empty()) {
    throw InputError(file,
                     "",
                     "found no data rows: expected at least 2 rows " +
                         std::string(kProfileLayout) + " on a uniform grid");
  }
  const CsvRow& first = table.has_header ? table.header : table.rows.front();
  const std::size_t columns = first.fields.size();
  const std::vector<std::string> roles = {"x", "r"};
  std::vector<std::pair<std::string, std::string>> mapping;
  std::vector<std::size_t> at = {0, 1};
  if (columns != 2 && Mapped(roles, options, &mapping) && mapping.size() == 2) {
    at = ResolveCsvColumns(table, roles, mapping, {kAbsent, kAbsent}, file);
  } else if (columns != 2) {
    throw InputError(file,
                     CsvLineWhere(first.line),
                     "found " + Columns(columns) +
                         (table.has_header ? " in the header" : "") +
                         ": expected 2 comma-separated columns x [m], r [m] "
                         "(or a column mapping of x and r)");
  } else {
    if (Mapped(roles, options, &mapping))
      at = ResolveCsvColumns(table, roles, mapping, at, file);
  }
  RequireColumns(table, columns, file, kProfileLayout);
  RequireRows(table, file, std::string(kProfileLayout) + " on a uniform grid");
  CheckHeaderUnit(
      table, at[0], options.position_unit, {"m", "mm"}, "position_unit", file);
  CheckHeaderUnit(table,
                  at[1],
                  options.irregularity_unit,
                  {"m", "mm", "um"},
                  "irregularity_unit",
                  file);

  ProfileGridCsv report;
  report.delimiter = table.delimiter;
  report.decimal_comma = table.decimal_comma;
  report.ignored_columns = columns - 2;
  const std::string& x_unit = options.position_unit.name;
  const std::string& r_unit = options.irregularity_unit.name;
  std::vector<double> x(table.rows.size()), q(table.rows.size());
  SampledProfile& out = report.profile;
  out.values.resize(table.rows.size());
  for (std::size_t j = 0; j < table.rows.size(); ++j) {
    const CsvRow& row = table.rows[j];
    const CsvNumber cx = ReadRequiredCsvNumber(row.fields[at[0]],
                                               table.decimal_comma,
                                               file,
                                               row.line,
                                               at[0] + 1,
                                               "position x",
                                               x_unit,
                                               kProfileGaps);
    const CsvNumber cr = ReadRequiredCsvNumber(row.fields[at[1]],
                                               table.decimal_comma,
                                               file,
                                               row.line,
                                               at[1] + 1,
                                               "irregularity r",
                                               r_unit,
                                               kProfileGaps);
    x[j] = cx.value * options.position_unit.scale;
    q[j] = cx.half_quantum * options.position_unit.scale;
    report.position_half_quantum = std::max(report.position_half_quantum, q[j]);
    out.values[j] = cr.value * options.irregularity_unit.scale;
  }
  const std::vector<CsvRow>& rows = table.rows;
  const std::size_t xc = at[0] + 1;
  const double step = x[1] - x[0];
  if (!(step > 0.0)) {
    throw InputError(
        file,
        CsvCellWhere(rows[1].line, xc),
        "x = " + Quoted(rows[1].fields[at[0]]) + " " + x_unit +
            " is not greater than x = " + Quoted(rows[0].fields[at[0]]) + " " +
            x_unit + " on line " + std::to_string(rows[0].line) +
            ": expected increasing positions x in " + x_unit +
            " on a uniform grid");
  }
  constexpr double kUlps = 8.0 * std::numeric_limits<double>::epsilon();
  for (std::size_t j = 2; j < x.size(); ++j) {
    const double here = x[j] - x[j - 1];
    const double scale = std::max(std::max(std::abs(x[0]), std::abs(x[1])),
                                  std::max(std::abs(x[j - 1]), std::abs(x[j])));
    const double strict = kCsvGridTolerance * step + kUlps * scale;
    const double rounding = q[0] + q[1] + q[j - 1] + q[j];
    const double deviation = std::abs(here - step);
    report.max_step_deviation = std::max(report.max_step_deviation, deviation);
    if (!(deviation <= strict)) report.rounding_allowed = true;
    if (!(deviation <= strict + rounding)) {
      const double ts = options.position_unit.scale;
      throw InputError(
          file,
          CsvCellWhere(rows[j].line, xc),
          "x = " + Quoted(rows[j].fields[at[0]]) + " " + x_unit + " is " +
              FormatNumber(here / ts, 9) + " " + x_unit +
              " after x = " + Quoted(rows[j - 1].fields[at[0]]) + " " + x_unit +
              " on line " + std::to_string(rows[j - 1].line) +
              ", but the grid spacing of lines " +
              std::to_string(rows[0].line) + " and " +
              std::to_string(rows[1].line) +
              " is dx = " + FormatNumber(step / ts, 9) + " " + x_unit +
              ": expected a uniform grid x_start + j dx (dx constant to "
              "1e-9 relative beyond the positions' printed precision)");
    }
  }
  out.x_start = x[0];
  const double span = x.back() - x.front();
  const double mean = span / static_cast<double>(x.size() - 1);
  // Rounded positions give dx only to their precision over the span; files
  // that need no allowance keep the 1e-12 rule (and their dx) unchanged.
  const double relative =
      report.rounding_allowed
          ? std::min(std::max(1e-12, (q.front() + q.back()) / span), 1e-6)
          : 1e-12;
  out.dx = ShortestNear(mean, relative);
  return report;
}

ProfileGridCsv LoadProfileGridCsvWith(const std::string& path,
                                      const CsvImportOptions& options) {
  return ParseProfileGridCsvWith(
      ReadWholeFile(path, "an irregularity CSV x [m], r [m] on a uniform grid"),
      path,
      options);
}

SampledProfile ParseProfileGridCsv(const std::string& text,
                                   const std::string& file) {
  return ParseProfileGridCsvWith(text, file, CsvImportOptions{}).profile;
}

SampledProfile LoadProfileGridCsv(const std::string& path) {
  return LoadProfileGridCsvWith(path, CsvImportOptions{}).profile;
}

}  // namespace railid
