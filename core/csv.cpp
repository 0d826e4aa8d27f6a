#include "core/csv.hpp"

#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace handover {
namespace {

std::vector<std::string> split_fields(std::string_view line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.emplace_back(line.substr(start));
      return fields;
    }
    fields.emplace_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::vector<CsvRow> split_lines(std::string_view text, const std::string& name) {
  std::vector<CsvRow> rows;
  int number = 0;
  while (!text.empty()) {
    const size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    rows.push_back({number, split_fields(line)});
  }
  if (rows.empty()) throw InputError(name, 0, "", "file is empty");
  return rows;
}

void check_widths(const CsvTable& table, size_t width) {
  for (const CsvRow& row : table.rows)
    if (row.fields.size() != width)
      throw InputError(table.file, row.line, "",
                       "expected " + std::to_string(width) + " fields, found " +
                           std::to_string(row.fields.size()) + " (truncated or malformed line)");
}

// Removes the leading lines that start with '#' (docs/traces.md) from `text`, returning the
// `# key: value` ones as metadata and setting `skipped` to the number of lines removed.
std::vector<std::pair<std::string, std::string>> take_leading_comments(std::string_view& text,
                                                                       int& skipped) {
  std::vector<std::pair<std::string, std::string>> metadata;
  skipped = 0;
  while (!text.empty() && text.front() == '#') {
    const size_t newline = text.find('\n');
    std::string_view line =
        text.substr(1, newline == std::string_view::npos ? newline : newline - 1);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++skipped;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
    const size_t colon = line.find(": ");
    if (colon == std::string_view::npos || colon == 0 ||
        line.substr(0, colon).find(' ') != std::string_view::npos)
      continue;  // a plain comment
    metadata.emplace_back(std::string(line.substr(0, colon)), std::string(line.substr(colon + 2)));
  }
  return metadata;
}

}  // namespace

int CsvTable::column(std::string_view name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw InputError(file, 1, std::string(name), "missing column");
}

CsvTable parse_csv(std::string_view text, const std::string& name) {
  int skipped = 0;
  auto metadata = take_leading_comments(text, skipped);
  std::vector<CsvRow> lines = split_lines(text, name);
  for (CsvRow& line : lines) line.line += skipped;
  CsvTable table{name, std::move(lines.front().fields), {}, std::move(metadata)};
  if (lines.front().line != skipped + 1)
    throw InputError(name, skipped + 1, "", "missing header line");
  table.rows.assign(std::make_move_iterator(lines.begin() + 1),
                    std::make_move_iterator(lines.end()));
  check_widths(table, table.header.size());
  return table;
}

CsvTable read_csv(const std::string& path) { return parse_csv(read_text_file(path), path); }

CsvTable read_csv_headerless(const std::string& path) {
  CsvTable table{path, {}, split_lines(read_text_file(path), path), {}};
  check_widths(table, table.rows.front().fields.size());
  return table;
}

double parse_number(const CsvTable& table, const CsvRow& row, int column) {
  const std::string& text = row.fields[column];
  std::string field = column < static_cast<int>(table.header.size())
                          ? table.header[column]
                          : "column " + std::to_string(column + 1);
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  while (begin < end && *begin == ' ') ++begin;
  if (begin < end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  while (ptr < end && *ptr == ' ') ++ptr;
  if (ec != std::errc() || ptr != end || begin == end)
    throw InputError(table.file, row.line, field, "expected a number, found '" + text + "'");
  if (!std::isfinite(value))
    throw InputError(table.file, row.line, field, "expected a finite number, found '" + text + "'");
  return value;
}

std::string format_number(double value) {
  char buffer[32];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ptr);
}

}  // namespace handover
