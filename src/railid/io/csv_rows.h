// SPDX-License-Identifier: MIT
// The lines of a comma-separated text file as every CSV reader of railid
// takes them (force records, irregularity profiles): the one place that
// decides what a content line and a field are.
#ifndef RAILID_IO_CSV_ROWS_H_
#define RAILID_IO_CSV_ROWS_H_

#include <cstddef>
#include <string>
#include <vector>

namespace railid {

/// One content line: its 1-based number in the file and its fields.
struct CsvRow {
  std::size_t line = 0;             ///< 1-based line number
  std::vector<std::string> fields;  ///< trimmed, at least one
};

/// `s` without leading and trailing spaces and tabs.
std::string TrimBlanks(const std::string& s);

/// The content lines of `text`: a UTF-8 byte-order mark on the first line,
/// the CR of CRLF line ends and everything from '#' on are dropped, blank
/// lines skipped; fields are split at commas and trimmed.
std::vector<CsvRow> SplitCsvRows(const std::string& text);

}  // namespace railid

#endif  // RAILID_IO_CSV_ROWS_H_
