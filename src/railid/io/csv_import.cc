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
#include "railid/core/parse.h"
#include "railid/io/csv_rows.h"

namespace railid {
namespace {

// The content of a CSV file: an optional header and the data rows.
struct CsvTable {
  bool has_header = false;
  CsvRow header;
  std::vector<CsvRow> rows;
};


// Nine significant digits, enough to tell neighbouring samples apart.
std::string LineWhere(std::size_t line) {
  return "line " + std::to_string(line);
}

std::string CellWhere(std::size_t line, std::size_t column) {
  return LineWhere(line) + ", column " + std::to_string(column);
}

std::string Columns(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " column" : " columns");
}

bool LooksNumeric(const std::string& field) {
  double x = 0.0;
  bool out_of_range = false;
  return ParseDouble(field, &x, &out_of_range) || out_of_range;
}

// The finite number in `field`, or an InputError at (line, column) saying
// that it is not a valid `description` in `unit`.
double ReadCell(const std::string& field,
                const std::string& file,
                std::size_t line,
                std::size_t column,
                const std::string& description,
                const std::string& unit) {
  const std::string expected = " is not a valid " + description +
                               ": expected a finite number in " + unit;
  double x = 0.0;
  bool out_of_range = false;
  if (field.empty()) {
    throw InputError(
        file, CellWhere(line, column), "an empty field" + expected);
  }
  if (!ParseDouble(field, &x, &out_of_range)) {
    throw InputError(
        file,
        CellWhere(line, column),
        "the text " + Quoted(field) +
            (out_of_range ? " (out of the range of a double)" : "") + expected);
  }
  if (!std::isfinite(x)) {
    throw InputError(
        file, CellWhere(line, column), "the text " + Quoted(field) + expected);
  }
  return x;
}

// Splits `text` into content rows. The first content line is the header
// when none of its fields is a number.
CsvTable SplitCsv(const std::string& text) {
  CsvTable table;
  bool first_content = true;
  for (CsvRow& row : SplitCsvRows(text)) {
    if (first_content) {
      first_content = false;
      if (std::none_of(row.fields.begin(), row.fields.end(), LooksNumeric)) {
        for (std::string& name : row.fields) {
          if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
            name = TrimBlanks(name.substr(1, name.size() - 2));
          }
        }
        table.has_header = true;
        table.header = std::move(row);
        continue;
      }
    }
    table.rows.push_back(std::move(row));
  }
  return table;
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

// "t", "time", "t [s]", "Time (s)", "time_s" -> true.
bool IsTimeName(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  for (const char* suffix : {"[s]", "(s)", "_s", "/s"}) {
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
                       LineWhere(row.line),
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

}  // namespace

ForceCsv ParseForceCsv(const std::string& text,
                       const std::string& file,
                       double sample_rate,
                       double x0,
                       const std::string& sample_rate_name) {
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
  const CsvTable table = SplitCsv(text);
  const std::string layout = std::string("expected ") + kForceLayout;
  if (table.rows.empty()) {
    throw InputError(file,
                     "",
                     "found no data rows: expected at least 2 rows of " +
                         std::string(kForceLayout));
  }
  const CsvRow& first = table.has_header ? table.header : table.rows.front();
  const std::size_t columns = first.fields.size();
  if (columns != 4 && columns != 5) {
    throw InputError(file,
                     LineWhere(first.line),
                     "found " + Columns(columns) +
                         (table.has_header ? " in the header" : "") + ": " +
                         layout);
  }
  if (table.has_header && columns == 4 && IsTimeName(first.fields[0])) {
    throw InputError(file,
                     CellWhere(first.line, 1),
                     "the header names a time column " +
                         Quoted(first.fields[0]) +
                         " but only 3 force columns follow: " + layout);
  }
  RequireColumns(table, columns, file, kForceLayout);
  RequireRows(table, file, std::string("of ") + kForceLayout);

  ForceCsv out;
  out.has_time = columns == 5;
  out.record.sample_rate = sample_rate;
  out.record.x0 = x0;
  out.data_rows = table.rows.size();
  const std::size_t offset = out.has_time ? 1 : 0;
  for (std::vector<double>& channel : out.record.contact_force) {
    channel.reserve(table.rows.size());
  }
  const double period = 1.0 / sample_rate;
  for (std::size_t n = 0; n < table.rows.size(); ++n) {
    const CsvRow& row = table.rows[n];
    if (out.has_time) {
      const double t =
          ReadCell(row.fields[0], file, row.line, 1, "time t", "s");
      if (n == 0) {
        out.t_first = t;
      } else {
        const double expected =
            out.t_first + static_cast<double>(n) / sample_rate;
        if (!(std::abs(t - expected) <= kCsvTimeTolerance * period)) {
          throw InputError(
              file,
              CellWhere(row.line, 1),
              "t = " + Quoted(row.fields[0]) + " s is not the time of sample " +
                  std::to_string(n) + ", t_0 + " + std::to_string(n) + " / (" +
                  FormatNumber(sample_rate, 9) +
                  " Hz) = " + FormatNumber(expected, 9) +
                  " s (t_0 = " + FormatNumber(out.t_first, 9) + " s on line " +
                  std::to_string(table.rows.front().line) +
                  "): expected uniform sampling at " + sample_rate_name + " " +
                  FormatNumber(sample_rate, 9) +
                  " Hz, to 1 % of a sample period");
        }
      }
    }
    for (std::size_t i = 0; i < 4; ++i) {
      out.record.contact_force[i].push_back(
          ReadCell(row.fields[i + offset],
                   file,
                   row.line,
                   i + offset + 1,
                   "wheel " + std::to_string(i + 1) + " contact force",
                   "N"));
    }
  }
  return out;
}

ForceCsv LoadForceCsv(const std::string& path,
                      double sample_rate,
                      double x0,
                      const std::string& sample_rate_name) {
  return ParseForceCsv(
      ReadWholeFile(path, std::string("a force CSV: ") + kForceLayout),
      path,
      sample_rate,
      x0,
      sample_rate_name);
}

SampledProfile ParseProfileGridCsv(const std::string& text,
                                   const std::string& file) {
  const CsvTable table = SplitCsv(text);
  if (table.rows.empty()) {
    throw InputError(file,
                     "",
                     "found no data rows: expected at least 2 rows " +
                         std::string(kProfileLayout) + " on a uniform grid");
  }
  const CsvRow& first = table.has_header ? table.header : table.rows.front();
  if (first.fields.size() != 2) {
    throw InputError(file,
                     LineWhere(first.line),
                     "found " + Columns(first.fields.size()) +
                         (table.has_header ? " in the header" : "") +
                         ": expected 2 comma-separated columns x [m], r [m]");
  }
  RequireColumns(table, 2, file, kProfileLayout);
  RequireRows(table, file, std::string(kProfileLayout) + " on a uniform grid");

  std::vector<double> x(table.rows.size());
  SampledProfile out;
  out.values.resize(table.rows.size());
  for (std::size_t j = 0; j < table.rows.size(); ++j) {
    const CsvRow& row = table.rows[j];
    x[j] = ReadCell(row.fields[0], file, row.line, 1, "position x", "m");
    out.values[j] =
        ReadCell(row.fields[1], file, row.line, 2, "irregularity r", "m");
  }
  const std::vector<CsvRow>& rows = table.rows;
  const double step = x[1] - x[0];
  if (!(step > 0.0)) {
    throw InputError(
        file,
        CellWhere(rows[1].line, 1),
        "x = " + Quoted(rows[1].fields[0]) +
            " m is not greater than x = " + Quoted(rows[0].fields[0]) +
            " m on line " + std::to_string(rows[0].line) +
            ": expected increasing positions x in m on a "
            "uniform grid");
  }
  constexpr double kUlps = 8.0 * std::numeric_limits<double>::epsilon();
  for (std::size_t j = 2; j < x.size(); ++j) {
    const double here = x[j] - x[j - 1];
    const double scale = std::max(std::max(std::abs(x[0]), std::abs(x[1])),
                                  std::max(std::abs(x[j - 1]), std::abs(x[j])));
    if (!(std::abs(here - step) <= kCsvGridTolerance * step + kUlps * scale)) {
      throw InputError(
          file,
          CellWhere(rows[j].line, 1),
          "x = " + Quoted(rows[j].fields[0]) + " m is " +
              FormatNumber(here, 9) +
              " m after x = " + Quoted(rows[j - 1].fields[0]) + " m on line " +
              std::to_string(rows[j - 1].line) +
              ", but the grid spacing of lines " +
              std::to_string(rows[0].line) + " and " +
              std::to_string(rows[1].line) +
              " is dx = " + FormatNumber(step, 9) +
              " m: expected a uniform grid x_start + j dx (dx constant to "
              "1e-9 relative)");
    }
  }
  out.x_start = x[0];
  const double mean =
      (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  out.dx = ShortestNear(mean, 1e-12);
  return out;
}

SampledProfile LoadProfileGridCsv(const std::string& path) {
  return ParseProfileGridCsv(
      ReadWholeFile(path, "an irregularity CSV x [m], r [m] on a uniform grid"),
      path);
}

}  // namespace railid
