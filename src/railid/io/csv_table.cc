// SPDX-License-Identifier: MIT
// Tables of measurement exports (io/csv_table.h).
#include "railid/io/csv_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/core/names.h"
#include "railid/core/parse.h"

namespace railid {
namespace {

std::string Unquoted(const std::string& s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"')
    return TrimBlanks(s.substr(1, s.size() - 2));
  return s;
}

// `field` with a decimal comma made a point.
std::string Normalised(const std::string& field, bool decimal_comma) {
  std::string s = Unquoted(field);
  if (decimal_comma) std::replace(s.begin(), s.end(), ',', '.');
  return s;
}

bool LooksNumeric(const std::string& field, bool decimal_comma) {
  double x = 0.0;
  bool out_of_range = false;
  return ParseDouble(Normalised(field, decimal_comma), &x, &out_of_range) ||
         out_of_range;
}

// Half a unit of the last digit of the number `s` ("1.250" -> 5e-4,
// "1.5e-3" -> 5e-5); 0 without a fraction.
double HalfQuantum(const std::string& s) {
  const std::size_t e = s.find_first_of("eE");
  const std::string mantissa = s.substr(0, e);
  const std::size_t point = mantissa.find('.');
  const int decimals = point == std::string::npos
                           ? 0
                           : static_cast<int>(mantissa.size() - point - 1);
  const int exponent =
      e == std::string::npos ? 0 : std::atoi(s.c_str() + e + 1);
  if (decimals == 0 && exponent == 0) return 0.0;
  return 0.5 * std::pow(10.0, exponent - decimals);
}

// The part of a header name before a trailing unit ("Time [ms]" -> "Time").
std::string WithoutUnit(const std::string& name) {
  const std::string unit = HeaderUnit(name);
  if (unit.empty()) return name;
  for (const char* open : {"[", "(", "_", "/"}) {
    const std::size_t at = name.rfind(open);
    if (at != std::string::npos && at > 0)
      return TrimBlanks(name.substr(0, at));
  }
  return name;
}

}  // namespace

std::string CsvLineWhere(std::size_t line) {
  return "line " + std::to_string(line);
}

std::string CsvCellWhere(std::size_t line, std::size_t column) {
  return CsvLineWhere(line) + ", column " + std::to_string(column);
}

std::string HeaderUnit(const std::string& raw) {
  const std::string name = TrimBlanks(raw);
  if (name.size() >= 3) {
    const char close = name.back();
    const char open = close == ']' ? '[' : close == ')' ? '(' : 0;
    if (open != 0) {
      const std::size_t at = name.rfind(open);
      if (at != std::string::npos && at > 0)
        return AsciiLower(
            TrimBlanks(name.substr(at + 1, name.size() - at - 2)));
    }
  }
  for (const char sep : {'_', '/'}) {
    const std::size_t at = name.rfind(sep);
    if (at != std::string::npos && at > 0 && at + 1 < name.size()) {
      const std::string unit = AsciiLower(name.substr(at + 1));
      for (const char* known : {"s", "ms", "n", "kn", "m", "mm", "um"})
        if (unit == known) return unit;
    }
  }
  return "";
}

CsvTable ReadCsvTable(const std::string& text, const CsvDialect& dialect) {
  CsvTable table;
  table.delimiter =
      dialect.delimiter != 0 ? dialect.delimiter : DetectCsvDelimiter(text);
  if (dialect.decimal == DecimalMark::kComma && table.delimiter == ',') {
    throw InputError("",
                     "delimiter",
                     "a decimal comma needs another field separator than "
                     "',': expected ';', tab or blanks");
  }
  std::vector<CsvRow> rows = SplitCsvRows(text, table.delimiter);
  if (dialect.decimal == DecimalMark::kComma) {
    table.decimal_comma = true;
  } else if (dialect.decimal == DecimalMark::kAuto && table.delimiter != ',') {
    for (const CsvRow& row : rows)
      for (const std::string& f : row.fields)
        table.decimal_comma = table.decimal_comma || f.find(',') != f.npos;
  }
  bool first = true;
  for (CsvRow& row : rows) {
    if (first) {
      first = false;
      if (std::none_of(
              row.fields.begin(), row.fields.end(), [&](const std::string& f) {
                return LooksNumeric(f, table.decimal_comma);
              })) {
        for (std::string& name : row.fields) name = Unquoted(name);
        table.has_header = true;
        table.header = std::move(row);
        continue;
      }
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

void FailMissingCell(const std::string& field,
                     const std::string& file,
                     std::size_t line,
                     std::size_t column,
                     const std::string& description,
                     const std::string& unit,
                     const std::string& why) {
  throw InputError(file,
                   CsvCellWhere(line, column),
                   (field.empty() ? std::string("an empty field")
                                  : "the text " + Quoted(field)) +
                       " (a missing sample) is not a valid " + description +
                       ": expected a finite number in " + unit + why);
}

CsvNumber ReadCsvNumber(const std::string& field,
                        bool decimal_comma,
                        const std::string& file,
                        std::size_t line,
                        std::size_t column,
                        const std::string& description,
                        const std::string& unit) {
  const std::string s = Normalised(field, decimal_comma);
  CsvNumber out;
  if (s.empty() || AsciiLower(s) == "nan") {
    out.missing = true;
    out.value = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  const std::string expected = " is not a valid " + description +
                               ": expected a finite number in " + unit;
  bool out_of_range = false;
  if (!ParseDouble(s, &out.value, &out_of_range) || !std::isfinite(out.value)) {
    throw InputError(
        file,
        CsvCellWhere(line, column),
        "the text " + Quoted(field) +
            (out_of_range ? " (out of the range of a double)" : "") + expected);
  }
  out.half_quantum = HalfQuantum(s);
  return out;
}

CsvNumber ReadRequiredCsvNumber(const std::string& field,
                                bool decimal_comma,
                                const std::string& file,
                                std::size_t line,
                                std::size_t column,
                                const std::string& description,
                                const std::string& unit,
                                const std::string& why) {
  const CsvNumber c = ReadCsvNumber(
      field, decimal_comma, file, line, column, description, unit);
  if (c.missing)
    FailMissingCell(field, file, line, column, description, unit, why);
  return c;
}

std::vector<std::size_t> ResolveCsvColumns(
    const CsvTable& table,
    const std::vector<std::string>& roles,
    const std::vector<std::pair<std::string, std::string>>& columns,
    const std::vector<std::size_t>& positional,
    const std::string& file) {
  std::vector<std::size_t> out = positional;
  const std::size_t width = table.has_header ? table.header.fields.size()
                            : table.rows.empty()
                                ? 0
                                : table.rows.front().fields.size();
  for (const auto& [role, name] : columns) {
    const auto it = std::find(roles.begin(), roles.end(), role);
    if (it == roles.end()) continue;  // a role of the other file
    const std::size_t k = static_cast<std::size_t>(it - roles.begin());
    char* end = nullptr;
    const long number = std::strtol(name.c_str(), &end, 10);
    if (!name.empty() && *end == '\0') {
      if (number < 1 || static_cast<std::size_t>(number) > width) {
        throw InputError("",
                         "columns",
                         file + ": " + role + "=" + name + ": the file has " +
                             std::to_string(width) +
                             " columns: expected a column number 1.." +
                             std::to_string(width) + " or a header name");
      }
      out[k] = static_cast<std::size_t>(number - 1);
      continue;
    }
    if (!table.has_header) {
      throw InputError("",
                       "columns",
                       file + ": " + role + "=" + name +
                           ": the file has no header row to find \"" + name +
                           "\" in: expected a column number");
    }
    const std::vector<std::string>& header = table.header.fields;
    std::size_t found = header.size();
    for (std::size_t c = 0; c < header.size() && found == header.size(); ++c)
      if (header[c] == name) found = c;
    for (std::size_t c = 0; c < header.size() && found == header.size(); ++c)
      if (AsciiLower(WithoutUnit(header[c])) == AsciiLower(WithoutUnit(name)))
        found = c;
    if (found == header.size()) {
      std::string names;
      for (const std::string& h : header)
        names += (names.empty() ? "" : ", ") + Quoted(h);
      const std::string closest = ClosestName(name, header);
      throw InputError(
          "",
          "columns",
          file + ": " + role + "=" + name + ": no column \"" + name +
              "\" in the header on line " + std::to_string(table.header.line) +
              " (" + names + ")" +
              (closest.empty() ? std::string()
                               : "; did you mean \"" + closest + "\"?"));
    }
    out[k] = found;
  }
  return out;
}

}  // namespace railid
