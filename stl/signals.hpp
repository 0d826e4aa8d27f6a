#pragma once
// The time series a formula is evaluated on: one strictly increasing time vector, and named
// numeric and categorical ("mode") columns sampled on it.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/trace.hpp"

namespace handover {

// A categorical column: each sample holds an index into `categories`, or -1 when unknown.
struct ModeColumn {
  std::vector<std::string> categories;
  std::vector<int> indices;

  // Index of a category, or -1 when it is not one of `categories`.
  int category(std::string_view name) const;
  // "empty, WAM2, both": for error messages that list what is allowed.
  std::string category_names() const;
};

class SignalTable {
 public:
  // Throws InputError unless there is at least one time and the times are finite and
  // strictly increasing.
  explicit SignalTable(std::vector<double> times_s);

  // Names share one namespace, must be identifiers ([A-Za-z_][A-Za-z0-9_]*) so a formula can
  // name them (a formula keyword such as `once` cannot be), and must be unique. Values must be
  // finite and have one entry per time.
  void add_numeric(std::string name, std::vector<double> values);
  // Categories must be unique and non-empty; every index must be -1 or name a category.
  void add_mode(std::string name, std::vector<std::string> categories, std::vector<int> indices);

  std::size_t size() const { return times_s_.size(); }
  const std::vector<double>& times_s() const { return times_s_; }

  // Lookup by name; throws InputError listing the known signals when the name is unknown or
  // names a column of the other kind.
  const std::vector<double>& numeric(std::string_view name) const;
  const ModeColumn& mode(std::string_view name) const;

  // Index-based access, for evaluators that resolve names once: -1 when absent.
  int numeric_count() const { return static_cast<int>(numeric_columns_.size()); }
  int mode_count() const { return static_cast<int>(mode_columns_.size()); }
  int numeric_index(std::string_view name) const;
  int mode_index(std::string_view name) const;
  const std::vector<double>& numeric(int index) const { return numeric_columns_[index]; }
  const ModeColumn& mode(int index) const { return mode_columns_[index]; }
  const std::string& numeric_name(int index) const { return numeric_names_[index]; }
  const std::string& mode_name(int index) const { return mode_names_[index]; }

  // "pos_x, pos_y, mode (mode)": every signal in insertion order, for error messages.
  std::string signal_names() const;

 private:
  void check_new_name(const std::string& name, std::size_t value_count) const;

  std::vector<double> times_s_;
  std::vector<std::string> numeric_names_;
  std::vector<std::vector<double>> numeric_columns_;
  std::vector<std::string> mode_names_;
  std::vector<ModeColumn> mode_columns_;
  std::vector<std::string> all_names_;  // insertion order, for messages
};

// The trace's standard columns (pos_x ... xd2_z, as in its CSV header) and extra columns as
// numeric signals; "mode" and "command" as mode signals (-1 where the trace has none).
SignalTable make_signal_table(const Trace& trace);

}  // namespace handover
