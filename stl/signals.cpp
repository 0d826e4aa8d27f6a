#include "stl/signals.hpp"

#include <cctype>
#include <cmath>
#include <utility>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/modes.hpp"

namespace handover {
namespace {

const char kSource[] = "signal table";

bool is_identifier(const std::string& name) {
  if (name.empty()) return false;
  const auto letter = [](char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
  };
  if (!letter(name[0])) return false;
  for (char c : name)
    if (!letter(c) && !std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

int find(const std::vector<std::string>& names, std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

int ModeColumn::category(std::string_view name) const { return find(categories, name); }

std::string ModeColumn::category_names() const {
  std::string text;
  for (const auto& name : categories) text += (text.empty() ? "" : ", ") + name;
  return text;
}

SignalTable::SignalTable(std::vector<double> times_s) : times_s_(std::move(times_s)) {
  if (times_s_.empty()) throw InputError(kSource, 0, "time", "needs at least one sample");
  for (std::size_t i = 0; i < times_s_.size(); ++i) {
    if (!std::isfinite(times_s_[i]))
      throw InputError(kSource, 0, "time", "sample " + std::to_string(i) + " is not finite");
    if (i > 0 && !(times_s_[i] > times_s_[i - 1]))
      throw InputError(kSource, 0, "time",
                       "times must increase strictly; " + format_number(times_s_[i]) +
                           " at sample " + std::to_string(i) + " follows " +
                           format_number(times_s_[i - 1]));
  }
}

void SignalTable::check_new_name(const std::string& name, std::size_t value_count) const {
  if (!is_identifier(name))
    throw InputError(kSource, 0, name,
                     "signal names must be identifiers ([A-Za-z_][A-Za-z0-9_]*) so formulas "
                     "can name them");
  if (find(all_names_, name) >= 0) throw InputError(kSource, 0, name, "duplicate signal name");
  if (value_count != times_s_.size())
    throw InputError(kSource, 0, name,
                     "has " + std::to_string(value_count) + " samples but there are " +
                         std::to_string(times_s_.size()) + " times");
}

void SignalTable::add_numeric(std::string name, std::vector<double> values) {
  check_new_name(name, values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw InputError(kSource, 0, name, "sample " + std::to_string(i) + " is not finite");
  all_names_.push_back(name);
  numeric_names_.push_back(std::move(name));
  numeric_columns_.push_back(std::move(values));
}

void SignalTable::add_mode(std::string name, std::vector<std::string> categories,
                           std::vector<int> indices) {
  check_new_name(name, indices.size());
  for (std::size_t c = 0; c < categories.size(); ++c) {
    if (categories[c].empty()) throw InputError(kSource, 0, name, "empty category name");
    if (find(categories, categories[c]) != static_cast<int>(c))
      throw InputError(kSource, 0, name, "duplicate category '" + categories[c] + "'");
  }
  const int category_count = static_cast<int>(categories.size());
  for (std::size_t i = 0; i < indices.size(); ++i)
    if (indices[i] < -1 || indices[i] >= category_count)
      throw InputError(kSource, 0, name,
                       "sample " + std::to_string(i) + " has category index " +
                           std::to_string(indices[i]) + "; expected -1 (unknown) to " +
                           std::to_string(category_count - 1));
  all_names_.push_back(name);
  mode_names_.push_back(std::move(name));
  mode_columns_.push_back(ModeColumn{std::move(categories), std::move(indices)});
}

int SignalTable::numeric_index(std::string_view name) const { return find(numeric_names_, name); }
int SignalTable::mode_index(std::string_view name) const { return find(mode_names_, name); }

const std::vector<double>& SignalTable::numeric(std::string_view name) const {
  const int index = numeric_index(name);
  if (index < 0)
    throw InputError(kSource, 0, std::string(name),
                     "unknown numeric signal; known signals: " + signal_names());
  return numeric_columns_[index];
}

const ModeColumn& SignalTable::mode(std::string_view name) const {
  const int index = mode_index(name);
  if (index < 0)
    throw InputError(kSource, 0, std::string(name),
                     "unknown mode signal; known signals: " + signal_names());
  return mode_columns_[index];
}

std::string SignalTable::signal_names() const {
  std::string text;
  for (const auto& name : all_names_) {
    if (!text.empty()) text += ", ";
    text += name;
    if (mode_index(name) >= 0) text += " (mode)";
  }
  return text;
}

SignalTable make_signal_table(const Trace& trace) {
  const std::size_t n = trace.samples.size();
  std::vector<double> times_s(n);
  for (std::size_t i = 0; i < n; ++i) times_s[i] = trace.samples[i].time_s;
  SignalTable table(std::move(times_s));

  // Same names and order as the trace CSV header.
  const std::vector<std::string>& columns = trace_standard_columns();
  const Vec3 TraceSample::*vectors[] = {&TraceSample::position_m, &TraceSample::velocity_m_per_s,
                                        &TraceSample::setpoint1_m, &TraceSample::setpoint2_m};
  for (int v = 0; v < 4; ++v)
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<double> values(n);
      for (std::size_t i = 0; i < n; ++i) values[i] = (trace.samples[i].*vectors[v])[axis];
      table.add_numeric(columns[1 + 3 * v + axis], std::move(values));
    }
  for (std::size_t c = 0; c < trace.extra_columns.size(); ++c) {
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = trace.extra(i, static_cast<int>(c));
    table.add_numeric(trace.extra_columns[c], std::move(values));
  }

  std::vector<std::string> modes, commands;
  for (GraspMode mode : kGraspModes) modes.emplace_back(to_string(mode));
  for (HandCommand command : kHandCommands) commands.emplace_back(to_string(command));
  std::vector<int> mode_indices(n, -1), command_indices(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (trace.samples[i].mode) mode_indices[i] = static_cast<int>(*trace.samples[i].mode);
    if (trace.samples[i].command) command_indices[i] = static_cast<int>(*trace.samples[i].command);
  }
  table.add_mode("mode", std::move(modes), std::move(mode_indices));
  table.add_mode("command", std::move(commands), std::move(command_indices));
  return table;
}

}  // namespace handover
