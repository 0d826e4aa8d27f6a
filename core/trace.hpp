#pragma once
// The time series every plant writes and every estimator and property reads.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/modes.hpp"

namespace handover {

using Vec3 = Eigen::Vector3d;

struct TraceSample {
  double time_s = 0.0;
  Vec3 position_m = Vec3::Zero();        // WAM2's endpoint as its encoders see it
  Vec3 velocity_m_per_s = Vec3::Zero();  // likewise
  Vec3 setpoint1_m = Vec3::Zero();       // x_d1, WAM1's endpoint set point
  Vec3 setpoint2_m = Vec3::Zero();       // x_d2
  std::optional<HandCommand> command;    // set on every sample of a command's window
  std::optional<GraspMode> mode;         // true grasp mode; unknown on hardware traces
};

struct Trace {
  std::vector<TraceSample> samples;
  // Further numeric columns after the standard ones (joint angles, forces, estimates...):
  // extra_values[row * extra_columns.size() + column].
  std::vector<std::string> extra_columns;
  std::vector<double> extra_values;

  // Appends a column; its values are given for every sample.
  void add_extra_column(const std::string& name, const std::vector<double>& values);
  // Index of an extra column, or -1.
  int extra_column(const std::string& name) const;
  double extra(size_t row, int column) const {
    return extra_values[row * extra_columns.size() + column];
  }
  bool has_true_mode() const;

  // What the trace was made with (plant, scenario, object_mass_kg, seed, trial, task, model,
  // their content hashes, tool_version...), written as `# key: value` lines before the header
  // (docs/traces.md). Keys are unique; set() replaces a key's value in place.
  std::vector<std::pair<std::string, std::string>> metadata;
  void set_metadata(const std::string& key, const std::string& value);
  // The value of a metadata key, or nullptr.
  const std::string* metadata_value(const std::string& key) const;
};

// A content hash of a file's bytes (FNV-1a, 64 bits, as 16 hex digits), to tell whether a file a
// trace names still holds what it held when the trace was made. Empty if the file is unreadable.
std::string file_content_hash(const std::string& path);

// The standard header, in order: time,pos_x,...,command,mode.
const std::vector<std::string>& trace_standard_columns();

// Reads and validates a trace CSV; throws InputError naming file, line and column.
Trace read_trace(const std::string& path);
// The same from CSV text; `name` stands for the file in messages.
Trace parse_trace(std::string_view text, const std::string& name);
// Writes atomically (temporary file, then rename); numbers round-trip exactly.
void write_trace(const Trace& trace, const std::string& path);

}  // namespace handover
