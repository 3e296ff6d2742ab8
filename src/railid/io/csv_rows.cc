// SPDX-License-Identifier: MIT
#include "railid/io/csv_rows.h"

namespace railid {

std::string TrimBlanks(const std::string& s) {
  const std::size_t begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const std::size_t end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

std::vector<CsvRow> SplitCsvRows(const std::string& text) {
  std::vector<CsvRow> rows;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) {
      line.erase(0, 3);  // UTF-8 byte-order mark
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (TrimBlanks(line).empty()) continue;
    CsvRow row;
    row.line = line_number;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = line.find(',', from);
      row.fields.push_back(TrimBlanks(line.substr(from, comma - from)));
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace railid
