// SPDX-License-Identifier: MIT
#include "railid/io/csv_rows.h"

namespace railid {
namespace {

// The content of each line (number, text): BOM, CR and comments dropped,
// blank lines skipped.
template <typename F>
void ForEachContentLine(const std::string& text, F&& f) {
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
    if (!f(line_number, line)) return;
  }
}

std::vector<std::string> SplitFields(const std::string& line, char delimiter) {
  std::vector<std::string> fields;
  if (delimiter == kBlankSeparator) {
    std::size_t from = line.find_first_not_of(" \t");
    while (from != std::string::npos) {
      const std::size_t end = line.find_first_of(" \t", from);
      fields.push_back(line.substr(from, end - from));
      from =
          end == std::string::npos ? end : line.find_first_not_of(" \t", end);
    }
    if (fields.empty()) fields.emplace_back();
    return fields;
  }
  std::size_t from = 0;
  while (true) {
    const std::size_t cut = line.find(delimiter, from);
    fields.push_back(TrimBlanks(line.substr(from, cut - from)));
    if (cut == std::string::npos) break;
    from = cut + 1;
  }
  return fields;
}

}  // namespace

std::string TrimBlanks(const std::string& s) {
  const std::size_t begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const std::size_t end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

std::vector<CsvRow> SplitCsvRows(const std::string& text, char delimiter) {
  std::vector<CsvRow> rows;
  ForEachContentLine(text, [&](std::size_t number, const std::string& line) {
    CsvRow row;
    row.line = number;
    row.fields = SplitFields(line, delimiter);
    rows.push_back(std::move(row));
    return true;
  });
  return rows;
}

char DetectCsvDelimiter(const std::string& text) {
  constexpr int kSampleLines = 50;
  std::vector<std::string> sample;
  ForEachContentLine(text, [&](std::size_t, const std::string& line) {
    sample.push_back(line);
    return static_cast<int>(sample.size()) < kSampleLines;
  });
  if (sample.empty()) return ',';
  for (const char candidate : {'\t', ';', ',', '|', kBlankSeparator}) {
    const std::size_t count = SplitFields(sample.front(), candidate).size();
    if (count < 2) continue;
    bool same = true;
    for (const std::string& line : sample)
      same = same && SplitFields(line, candidate).size() == count;
    if (same) return candidate;
  }
  return ',';
}

std::string DescribeCsvDelimiter(char delimiter) {
  if (delimiter == '\t') return "tab";
  if (delimiter == kBlankSeparator) return "blanks";
  return std::string("'") + delimiter + "'";
}

}  // namespace railid
