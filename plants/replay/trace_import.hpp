#pragma once
// Import of recorded data (libbarrett's exportCSV, a lab's own logger) into a standard trace
// through a column-mapping YAML (docs/hardware.md): which source column holds each trace column,
// in which units (value = scale · source + offset), the time base, optionally the endpoint from
// joint angles through the arm's forward kinematics, and set points and hand commands from a
// task file when the recording lacks them.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "core/task.hpp"
#include "core/trace.hpp"

namespace handover {

// One source column (a header name, or a 1-based index written as digits) and its units.
struct SourceColumn {
  std::string reference;
  double scale = 1.0;
  double offset = 0.0;
  int line = 0;       // in the mapping file, for errors found once the source is read
  std::string field;  // dotted path in the mapping file
};

struct JointAngleSource {
  std::array<SourceColumn, 4> angles;                     // q1..q4, to rad by `scale`
  std::optional<std::array<SourceColumn, 4>> velocities;  // q̇1..q̇4, to rad/s by the same scale
  std::string arm_file;  // arm parameters (configs/arm_wam2.yaml), relative to the mapping
};

struct ImportMapping {
  std::string file;
  bool header = false;  // the source's first line names its columns
  SourceColumn time;    // to seconds by scale and offset
  bool start_at_zero = true;
  std::optional<double> resample_period_s;  // linear interpolation onto k·period
  // Numeric standard columns (pos_x ... xd2_z) read directly from the source.
  std::vector<std::pair<std::string, SourceColumn>> columns;
  std::optional<SourceColumn> command;  // text: blank or a command name
  std::optional<SourceColumn> mode;     // text: blank or a mode name
  std::optional<JointAngleSource> joint_angles;
  std::vector<std::pair<std::string, SourceColumn>> extras;  // kept as extra trace columns

  static ImportMapping load(const std::string& path);
  static ImportMapping read(const ConfigMap& root);
};

// Reads `source_path` through the mapping. `task` supplies x_d1, x_d2 (sampled at each time)
// and the hand commands (from its windows) where the mapping gives none; its time 0 is the
// trace's time 0. Throws InputError naming the mapping or the source file, line and field.
Trace import_trace(const ImportMapping& mapping, const std::string& source_path,
                   const Plan* plan = nullptr);

}  // namespace handover
