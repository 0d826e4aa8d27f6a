#pragma once
// Plain comma-separated tables: every field remembers its line, so errors can point at it.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace handover {

struct CsvRow {
  int line = 0;  // 1-based line number in the file
  std::vector<std::string> fields;
};

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  // `# key: value` comment lines before the header (docs/traces.md), in file order; other
  // leading `#` lines are comments and are skipped.
  std::vector<std::pair<std::string, std::string>> metadata;

  // Index of a header column; throws InputError naming the missing column when absent.
  int column(std::string_view name) const;
};

// Reads a table whose first line (after any leading `#` lines) is a header. Rejects an empty file,
// a missing header and rows whose field count differs from the header's (a truncated line, for
// instance).
CsvTable read_csv(const std::string& path);
// The same from text already in memory (tests, fuzzing); `name` stands for the file in messages.
CsvTable parse_csv(std::string_view text, const std::string& name);

// Reads a table that has no header row (e.g. libbarrett's exportCSV); `header` stays empty and
// all rows must have the same number of fields as the first.
CsvTable read_csv_headerless(const std::string& path);

// Parses a finite double; throws InputError naming file, line and column otherwise.
double parse_number(const CsvTable& table, const CsvRow& row, int column);

// Shortest decimal text that reads back to exactly the same double.
std::string format_number(double value);

}  // namespace handover
