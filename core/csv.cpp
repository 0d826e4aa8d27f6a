#include "core/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>

#include "core/error.hpp"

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

std::vector<CsvRow> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open file for reading");
  std::vector<CsvRow> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    rows.push_back({number, split_fields(line)});
  }
  if (in.bad()) throw InputError(path, number, "", "read error");
  if (rows.empty()) throw InputError(path, 0, "", "file is empty");
  return rows;
}

void check_widths(const CsvTable& table, size_t width) {
  for (const CsvRow& row : table.rows)
    if (row.fields.size() != width)
      throw InputError(table.file, row.line, "",
                       "expected " + std::to_string(width) + " fields, found " +
                           std::to_string(row.fields.size()) + " (truncated or malformed line)");
}

}  // namespace

int CsvTable::column(std::string_view name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw InputError(file, 1, std::string(name), "missing column");
}

CsvTable read_csv(const std::string& path) {
  std::vector<CsvRow> lines = read_lines(path);
  CsvTable table{path, std::move(lines.front().fields), {}};
  if (lines.front().line != 1) throw InputError(path, 1, "", "missing header line");
  table.rows.assign(std::make_move_iterator(lines.begin() + 1),
                    std::make_move_iterator(lines.end()));
  check_widths(table, table.header.size());
  return table;
}

CsvTable read_csv_headerless(const std::string& path) {
  CsvTable table{path, {}, read_lines(path)};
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
