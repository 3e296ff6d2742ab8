// SPDX-License-Identifier: MIT
// The lines of a delimited text file as every CSV reader of railid takes
// them (force records, irregularity profiles): the one place that decides
// what a content line and a field are, and which separator a file uses.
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

/// The field separator ' ' stands for any run of spaces and tabs.
inline constexpr char kBlankSeparator = ' ';

/// `s` without leading and trailing spaces and tabs.
std::string TrimBlanks(const std::string& s);

/// The content lines of `text`: a UTF-8 byte-order mark on the first line,
/// the CR of CRLF line ends and everything from '#' on are dropped, blank
/// lines skipped; fields are split at `delimiter` (kBlankSeparator: at runs
/// of blanks) and trimmed.
std::vector<CsvRow> SplitCsvRows(const std::string& text, char delimiter = ',');

/// The separator of `text` (its first 50 content lines): the first of tab,
/// ';', ',', '|' that splits every such line into the same number (> 1) of
/// fields, else runs of blanks if they do, else ','. (';' before ',' so that
/// "1,5;2,5" is two fields with decimal commas.)
char DetectCsvDelimiter(const std::string& text);

/// "','", "';'", "tab", "'|'", "blanks" for messages.
std::string DescribeCsvDelimiter(char delimiter);

}  // namespace railid

#endif  // RAILID_IO_CSV_ROWS_H_
