#include "core/trace.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "core/atomic_file.hpp"
#include "core/content_hash.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"

namespace handover {
namespace {

constexpr int kCommandColumn = 13;
constexpr int kModeColumn = 14;
constexpr int kStandardColumnCount = 15;

void read_vector(const CsvTable& table, const CsvRow& row, int first, Vec3& out) {
  for (int i = 0; i < 3; ++i) out[i] = parse_number(table, row, first + i);
}

}  // namespace

const std::vector<std::string>& trace_standard_columns() {
  static const std::vector<std::string> columns = {"time",  "pos_x", "pos_y", "pos_z",   "vel_x",
                                                   "vel_y", "vel_z", "xd1_x", "xd1_y",   "xd1_z",
                                                   "xd2_x", "xd2_y", "xd2_z", "command", "mode"};
  return columns;
}

void Trace::add_extra_column(const std::string& name, const std::vector<double>& values) {
  if (values.size() != samples.size())
    throw std::invalid_argument("extra column '" + name + "' has the wrong length");
  if (extra_column(name) >= 0)
    throw std::invalid_argument("extra column '" + name + "' exists already");
  const size_t old_width = extra_columns.size();
  std::vector<double> merged;
  merged.reserve(samples.size() * (old_width + 1));
  for (size_t row = 0; row < samples.size(); ++row) {
    merged.insert(merged.end(), extra_values.begin() + row * old_width,
                  extra_values.begin() + (row + 1) * old_width);
    merged.push_back(values[row]);
  }
  extra_columns.push_back(name);
  extra_values = std::move(merged);
}

int Trace::extra_column(const std::string& name) const {
  auto it = std::find(extra_columns.begin(), extra_columns.end(), name);
  return it == extra_columns.end() ? -1 : static_cast<int>(it - extra_columns.begin());
}

void Trace::set_metadata(const std::string& key, const std::string& value) {
  for (auto& [existing, old_value] : metadata)
    if (existing == key) {
      old_value = value;
      return;
    }
  metadata.emplace_back(key, value);
}

const std::string* Trace::metadata_value(const std::string& key) const {
  for (const auto& [existing, value] : metadata)
    if (existing == key) return &value;
  return nullptr;
}

std::string file_content_hash(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const std::exception&) {
    return "";
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(content_hash(text)));
  return hex;
}

bool Trace::has_true_mode() const {
  return !samples.empty() && std::all_of(samples.begin(), samples.end(),
                                         [](const TraceSample& s) { return s.mode.has_value(); });
}

Trace read_trace(const std::string& path) { return parse_trace(read_text_file(path), path); }

Trace parse_trace(std::string_view text, const std::string& name) {
  const CsvTable table = parse_csv(text, name);
  const auto& standard = trace_standard_columns();
  if (table.header.size() < standard.size() ||
      !std::equal(standard.begin(), standard.end(), table.header.begin())) {
    for (size_t i = 0; i < standard.size(); ++i)
      if (i >= table.header.size() || table.header[i] != standard[i])
        throw InputError(name, 1, standard[i],
                         "header must start with the standard columns; expected '" + standard[i] +
                             "' as column " + std::to_string(i + 1));
  }
  Trace trace;
  trace.metadata = table.metadata;
  trace.extra_columns.assign(table.header.begin() + kStandardColumnCount, table.header.end());
  trace.samples.reserve(table.rows.size());
  for (const CsvRow& row : table.rows) {
    TraceSample sample;
    sample.time_s = parse_number(table, row, 0);
    if (!trace.samples.empty() && sample.time_s <= trace.samples.back().time_s)
      throw InputError(name, row.line, "time",
                       "times must increase strictly; " + row.fields[0] + " follows " +
                           format_number(trace.samples.back().time_s));
    read_vector(table, row, 1, sample.position_m);
    read_vector(table, row, 4, sample.velocity_m_per_s);
    read_vector(table, row, 7, sample.setpoint1_m);
    read_vector(table, row, 10, sample.setpoint2_m);
    if (const std::string& text = row.fields[kCommandColumn]; !text.empty()) {
      sample.command = parse_hand_command(text);
      if (!sample.command)
        throw InputError(
            name, row.line, "command",
            "unknown command '" + text + "'; expected blank or one of " + hand_command_names());
    }
    if (const std::string& text = row.fields[kModeColumn]; !text.empty()) {
      sample.mode = parse_grasp_mode(text);
      if (!sample.mode)
        throw InputError(
            name, row.line, "mode",
            "unknown mode '" + text + "'; expected blank or one of " + grasp_mode_names());
    }
    for (size_t column = kStandardColumnCount; column < table.header.size(); ++column)
      trace.extra_values.push_back(parse_number(table, row, static_cast<int>(column)));
    trace.samples.push_back(sample);
  }
  return trace;
}

void write_trace(const Trace& trace, const std::string& path) {
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  for (const auto& [key, value] : trace.metadata) out << "# " << key << ": " << value << '\n';
  const auto& standard = trace_standard_columns();
  for (size_t i = 0; i < standard.size(); ++i) out << (i ? "," : "") << standard[i];
  for (const std::string& name : trace.extra_columns) out << ',' << name;
  out << '\n';
  for (size_t row = 0; row < trace.samples.size(); ++row) {
    const TraceSample& s = trace.samples[row];
    out << format_number(s.time_s);
    for (const Vec3* v : {&s.position_m, &s.velocity_m_per_s, &s.setpoint1_m, &s.setpoint2_m})
      for (int i = 0; i < 3; ++i) out << ',' << format_number((*v)[i]);
    out << ',' << (s.command ? to_string(*s.command) : "");
    out << ',' << (s.mode ? to_string(*s.mode) : "");
    for (size_t column = 0; column < trace.extra_columns.size(); ++column)
      out << ',' << format_number(trace.extra(row, static_cast<int>(column)));
    out << '\n';
  }
  file.commit();
}

}  // namespace handover
