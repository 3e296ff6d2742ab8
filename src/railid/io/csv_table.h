// SPDX-License-Identifier: MIT
// The table of a measurement export (docs/import.md): separator and decimal
// mark, an optional header row, columns chosen by role (header name or
// 1-based index), and numeric cells read with their printed precision and
// as missing when empty or NaN. The force and irregularity readers
// (csv_import.h) are built on it.
#ifndef RAILID_IO_CSV_TABLE_H_
#define RAILID_IO_CSV_TABLE_H_

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "railid/io/csv_rows.h"

namespace railid {

/// The decimal mark of the numbers.
enum class DecimalMark {
  kAuto,   ///< ',' when the separator is not ',' and a data cell has one
  kPoint,  ///< 1.25
  kComma,  ///< 1,25 (needs a separator other than ',')
};

/// A file unit: its name (messages, header check) and SI value of one unit.
struct CsvUnit {
  std::string name;    ///< "N", "kN", "m", "mm", "um", "s", "ms"
  double scale = 1.0;  ///< SI value of 1 file unit
};

/// How a delimited file is read.
struct CsvDialect {
  char delimiter = 0;  ///< 0: detected (DetectCsvDelimiter); kBlankSeparator
  DecimalMark decimal = DecimalMark::kAuto;  ///< decimal mark
  /// Role ("t", "F1", "x", ...) -> header name or 1-based column number;
  /// roles not listed are found by position. Other columns are ignored.
  std::vector<std::pair<std::string, std::string>> columns;
};

/// The content of a file: the dialect in use, an optional header, the rows.
struct CsvTable {
  char delimiter = ',';        ///< the separator used
  bool decimal_comma = false;  ///< numbers have a decimal comma
  bool has_header = false;     ///< the first content line names columns
  CsvRow header;               ///< when has_header
  std::vector<CsvRow> rows;    ///< data rows
};

/// Splits `text` as `dialect` says (InputError at "delimiter" for a decimal
/// comma with ',' as separator). The first content line is the header when
/// none of its fields is a number; quotes around names are dropped.
CsvTable ReadCsvTable(const std::string& text, const CsvDialect& dialect);

/// A numeric cell.
struct CsvNumber {
  double value = 0.0;    ///< in file units; NaN when missing
  bool missing = false;  ///< empty field, or "NaN" in any case
  /// Half a unit of the last printed digit, in file units (0.5e-3 for
  /// "1.250"); 0 for a number printed without fraction ("12"), taken exact.
  double half_quantum = 0.0;
};

/// Reads `field` (decimal comma replaced when `decimal_comma`). Missing
/// (empty, NaN) is returned as such; anything else that is not a finite
/// number is an InputError at "line L, column C" saying it is not a valid
/// `description` in `unit`.
CsvNumber ReadCsvNumber(const std::string& field,
                        bool decimal_comma,
                        const std::string& file,
                        std::size_t line,
                        std::size_t column,
                        const std::string& description,
                        const std::string& unit);

/// The InputError for a missing cell where a number is required.
[[noreturn]] void FailMissingCell(const std::string& field,
                                  const std::string& file,
                                  std::size_t line,
                                  std::size_t column,
                                  const std::string& description,
                                  const std::string& unit,
                                  const std::string& why);

/// ReadCsvNumber, with a missing cell an error (FailMissingCell, `why`).
CsvNumber ReadRequiredCsvNumber(const std::string& field,
                                bool decimal_comma,
                                const std::string& file,
                                std::size_t line,
                                std::size_t column,
                                const std::string& description,
                                const std::string& unit,
                                const std::string& why);

/// 0-based indices of `roles` in `table`: those mapped in `columns` by a
/// header name (exact, then ignoring case and a trailing unit "[kN]",
/// "(ms)") or a 1-based number; InputError at "columns" naming the role,
/// the header names and the closest one when not found. Unmapped roles take
/// the `positional` index given (SIZE_MAX: the role is absent).
std::vector<std::size_t> ResolveCsvColumns(
    const CsvTable& table,
    const std::vector<std::string>& roles,
    const std::vector<std::pair<std::string, std::string>>& columns,
    const std::vector<std::size_t>& positional,
    const std::string& file);

/// The unit a header name states at its end ("F1 [kN]", "Time (ms)",
/// "x_mm", "x/mm"), lower-case; "" when none.
std::string HeaderUnit(const std::string& name);

/// "line L" and "line L, column C".
std::string CsvLineWhere(std::size_t line);
std::string CsvCellWhere(std::size_t line, std::size_t column);

}  // namespace railid

#endif  // RAILID_IO_CSV_TABLE_H_
