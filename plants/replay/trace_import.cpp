#include "plants/replay/trace_import.hpp"

#include <algorithm>
#include <filesystem>

#include "core/config_schema.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/trace_resampling.hpp"
#include "robot/arm_model.hpp"

namespace handover {
namespace {

constexpr std::array<const char*, 3> kAxes = {"x", "y", "z"};

// {column, scale, offset}: value = scale · source + offset; the time's scale must be positive.
const ConfigSchema<SourceColumn>& source_column_schema(bool time) {
  using S = SourceColumn;
  auto make = [](Range scale) {
    return ConfigSchema<S>{{
                               field("column", &S::reference),
                               field("scale", &S::scale, Presence::kOptional, scale),
                               field("offset", &S::offset, Presence::kOptional),
                           },
                           [](const ConfigMap& map, const S& column) {
                             if (column.scale == 0.0)
                               throw map.error("scale", "scale must not be 0");
                           }};
  };
  static const ConfigSchema<S> values = make({}), times = make(kPositive);
  return time ? times : values;
}

SourceColumn read_source_column(const ConfigMap& spec, bool time = false) {
  SourceColumn column = source_column_schema(time).read(spec);
  column.line = spec.line("column");
  column.field = spec.field("column");
  return column;
}

SourceColumn read_source_column(const ConfigMap& map, const std::string& key) {
  return read_source_column(map.map(key));
}

std::array<SourceColumn, 4> read_joint_columns(const ConfigMap& map, const std::string& key,
                                               double scale) {
  const std::vector<std::string> references = map.text_list(key);
  if (references.size() != 4)
    throw map.error(key, "expected 4 source columns (one per WAM4 joint), found " +
                             std::to_string(references.size()));
  std::array<SourceColumn, 4> columns;
  for (int j = 0; j < 4; ++j)
    columns[j] = {references[j], scale, 0.0, map.line(key),
                  map.field(key) + "[" + std::to_string(j) + "]"};
  return columns;
}

const SourceColumn* find_column(const ImportMapping& mapping, const std::string& name) {
  for (const auto& [trace_column, source] : mapping.columns)
    if (trace_column == name) return &source;
  return nullptr;
}

// A vector (pos, vel, xd1, xd2) is mapped whole or not at all.
bool vector_mapped(const ImportMapping& mapping, const ConfigMap& columns,
                   const std::string& prefix) {
  int mapped = 0;
  for (const char* axis : kAxes) mapped += find_column(mapping, prefix + "_" + axis) != nullptr;
  if (mapped != 0 && mapped != 3)
    throw columns.error(prefix + "_x", "map all of " + prefix + "_x, " + prefix + "_y, " + prefix +
                                           "_z or none of them");
  return mapped == 3;
}

bool is_index(const std::string& reference) {
  return !reference.empty() && std::all_of(reference.begin(), reference.end(),
                                           [](char c) { return c >= '0' && c <= '9'; });
}

// The source column a mapping entry names, checked against the source's width and header.
int resolve(const ImportMapping& mapping, const CsvTable& table, const SourceColumn& column) {
  const size_t width =
      table.header.empty() ? table.rows.front().fields.size() : table.header.size();
  if (is_index(column.reference)) {
    const long index = std::stol(column.reference);
    if (index < 1 || index > static_cast<long>(width))
      throw InputError(mapping.file, column.line, column.field,
                       "column " + column.reference + " is out of range: " + table.file + " has " +
                           std::to_string(width) + " columns (indices start at 1)");
    return static_cast<int>(index - 1);
  }
  if (!mapping.header)
    throw InputError(mapping.file, column.line, column.field,
                     "'" + column.reference +
                         "' is a name, but the source has no header "
                         "(source.header: false); give a 1-based column index");
  const auto it = std::find(table.header.begin(), table.header.end(), column.reference);
  if (it == table.header.end())
    throw InputError(mapping.file, column.line, column.field,
                     "no column named '" + column.reference + "' in the header of " + table.file);
  return static_cast<int>(it - table.header.begin());
}

class SourceReader {
 public:
  SourceReader(const ImportMapping& mapping, const CsvTable& table)
      : mapping_(mapping), table_(table) {}
  // scale · value + offset at every row.
  std::vector<double> numbers(const SourceColumn& column) const {
    const int index = resolve(mapping_, table_, column);
    std::vector<double> values;
    values.reserve(table_.rows.size());
    for (const CsvRow& row : table_.rows)
      values.push_back(column.scale * parse_number(table_, row, index) + column.offset);
    return values;
  }
  template <typename Parse>
  auto events(const SourceColumn& column, Parse parse, const std::string& what,
              const std::string& allowed) const {
    const int index = resolve(mapping_, table_, column);
    std::vector<decltype(parse(std::string_view()))> values;
    for (const CsvRow& row : table_.rows) {
      const std::string& text = row.fields[index];
      values.push_back(text.empty() ? decltype(parse(text)){} : parse(text));
      if (!text.empty() && !values.back())
        throw InputError(
            table_.file, row.line, column_name(index),
            "unknown " + what + " '" + text + "'; expected blank or one of " + allowed);
    }
    return values;
  }
  size_t rows() const { return table_.rows.size(); }
  int line(size_t row) const { return table_.rows[row].line; }

 private:
  std::string column_name(int index) const {
    return table_.header.empty() ? "column " + std::to_string(index + 1) : table_.header[index];
  }
  const ImportMapping& mapping_;
  const CsvTable& table_;
};

std::vector<Vec3> read_vector(const ImportMapping& mapping, const SourceReader& source,
                              const std::string& prefix) {
  std::vector<Vec3> values(source.rows());
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> axis = source.numbers(*find_column(mapping, prefix + "_" + kAxes[i]));
    for (size_t row = 0; row < values.size(); ++row) values[row][i] = axis[row];
  }
  return values;
}

std::vector<JointVector> read_joints(const SourceReader& source,
                                     const std::array<SourceColumn, 4>& columns) {
  std::vector<JointVector> values(source.rows());
  for (int j = 0; j < 4; ++j) {
    const std::vector<double> joint = source.numbers(columns[j]);
    for (size_t row = 0; row < values.size(); ++row) values[row][j] = joint[row];
  }
  return values;
}

// Velocity by central differences (one-sided at the ends): what a differencing encoder sees.
std::vector<Vec3> differentiate(const std::vector<double>& times_s,
                                const std::vector<Vec3>& positions) {
  std::vector<Vec3> velocities(positions.size(), Vec3::Zero());
  const size_t last = positions.size() - 1;
  for (size_t k = 0; k <= last && last > 0; ++k) {
    const size_t before = k == 0 ? 0 : k - 1, after = k == last ? last : k + 1;
    velocities[k] = (positions[after] - positions[before]) / (times_s[after] - times_s[before]);
  }
  return velocities;
}

}  // namespace

ImportMapping ImportMapping::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

ImportMapping ImportMapping::read(const ConfigMap& root) {
  ImportMapping mapping;
  mapping.file = root.file();
  using M = ImportMapping;
  static const ConfigSchema<M> source{field("header", &M::header, Presence::kOptional)};
  source.read_into(root.map("source"), mapping);
  const ConfigMap time = root.map("time");
  mapping.start_at_zero = time.boolean_or("start_at_zero", true);
  mapping.time = read_source_column(time, true);
  if (root.has("resample_period_s"))
    mapping.resample_period_s = root.number("resample_period_s", kPositive);

  const ConfigMap columns =
      root.has("columns") ? root.map("columns") : ConfigMap::load_text("{}", root.file());
  const auto& standard = trace_standard_columns();
  for (const std::string& name : columns.keys()) {
    if (name == "command")
      mapping.command = read_source_column(columns, name);
    else if (name == "mode")
      mapping.mode = read_source_column(columns, name);
    else if (name == "time")
      throw columns.error(name, "map the time under 'time:', not 'columns:'");
    else if (std::find(standard.begin() + 1, standard.begin() + 13, name) != standard.begin() + 13)
      mapping.columns.emplace_back(name, read_source_column(columns, name));
    else
      throw columns.error(
          name, "unknown trace column '" + name + "'; expected pos_x ... xd2_z, command or mode");
  }
  const bool positions = vector_mapped(mapping, columns, "pos");
  const bool velocities = vector_mapped(mapping, columns, "vel");
  vector_mapped(mapping, columns, "xd1");
  vector_mapped(mapping, columns, "xd2");

  if (root.has("joint_angles")) {
    const ConfigMap joints = root.map("joint_angles");
    if (positions)
      throw joints.error("columns",
                         "positions come from pos_x..pos_z or from joint angles, not both");
    const double scale = joints.number_or("scale", 1.0, kPositive);
    JointAngleSource source_joints;
    source_joints.angles = read_joint_columns(joints, "columns", scale);
    if (joints.has("velocity_columns")) {
      if (velocities)
        throw joints.error("velocity_columns",
                           "velocities come from vel_x..vel_z or from joint velocities, not both");
      source_joints.velocities = read_joint_columns(joints, "velocity_columns", scale);
    }
    const std::filesystem::path arm = joints.text("arm");
    source_joints.arm_file =
        arm.is_absolute() ? arm.string()
                          : (std::filesystem::path(mapping.file).parent_path() / arm).string();
    joints.reject_unknown_keys();
    mapping.joint_angles = std::move(source_joints);
  } else if (!positions) {
    throw root.error("columns", "map pos_x, pos_y, pos_z under 'columns:' or give 'joint_angles:'");
  }
  if (root.has("extras")) {
    const ConfigMap extras = root.map("extras");
    for (const std::string& name : extras.keys()) {
      if (std::find(standard.begin(), standard.end(), name) != standard.end())
        throw extras.error(name,
                           "'" + name + "' is a standard trace column; map it under 'columns:'");
      mapping.extras.emplace_back(name, read_source_column(extras, name));
    }
  }
  columns.reject_unknown_keys();
  root.reject_unknown_keys();
  return mapping;
}

Trace import_trace(const ImportMapping& mapping, const std::string& source_path, const Plan* plan) {
  const CsvTable table = mapping.header ? read_csv(source_path) : read_csv_headerless(source_path);
  const SourceReader source(mapping, table);
  std::vector<double> times = source.numbers(mapping.time);
  const double first_time = times.front();
  for (size_t row = 0; row < times.size(); ++row) {
    if (mapping.start_at_zero) times[row] -= first_time;
    if (row > 0 && !(times[row] > times[row - 1]))
      throw InputError(source_path, source.line(row), "time",
                       "times must increase strictly; " + format_number(times[row]) +
                           " s follows " + format_number(times[row - 1]) + " s");
  }
  if (times.size() < 2) throw InputError(source_path, 0, "", "a trace needs at least two samples");

  std::vector<Vec3> positions, velocities;
  if (mapping.joint_angles) {
    const ArmModel arm(load_wam4_parameters(mapping.joint_angles->arm_file));
    const std::vector<JointVector> angles = read_joints(source, mapping.joint_angles->angles);
    for (const JointVector& q : angles) positions.push_back(arm.tool_position_m(q));
    if (mapping.joint_angles->velocities) {
      const std::vector<JointVector> rates = read_joints(source, *mapping.joint_angles->velocities);
      for (size_t row = 0; row < angles.size(); ++row)
        velocities.push_back(arm.position_jacobian(angles[row]) * rates[row]);  // ẋ = J(q) q̇
    }
  } else {
    positions = read_vector(mapping, source, "pos");
  }
  if (find_column(mapping, "vel_x")) velocities = read_vector(mapping, source, "vel");
  if (velocities.empty()) velocities = differentiate(times, positions);

  Trace trace;
  trace.samples.resize(times.size());
  const bool setpoint1 = find_column(mapping, "xd1_x"), setpoint2 = find_column(mapping, "xd2_x");
  const std::vector<Vec3> setpoints1 =
      setpoint1 ? read_vector(mapping, source, "xd1") : std::vector<Vec3>{};
  const std::vector<Vec3> setpoints2 =
      setpoint2 ? read_vector(mapping, source, "xd2") : std::vector<Vec3>{};
  for (size_t row = 0; row < times.size(); ++row) {
    TraceSample& s = trace.samples[row];
    s.time_s = times[row];
    s.position_m = positions[row];
    s.velocity_m_per_s = velocities[row];
    if (setpoint1) s.setpoint1_m = setpoints1[row];
    if (setpoint2) s.setpoint2_m = setpoints2[row];
  }
  if (mapping.command) {
    const auto commands =
        source.events(*mapping.command, parse_hand_command, "command", hand_command_names());
    for (size_t row = 0; row < times.size(); ++row) trace.samples[row].command = commands[row];
  }
  if (mapping.mode) {
    const auto modes = source.events(*mapping.mode, parse_grasp_mode, "mode", grasp_mode_names());
    for (size_t row = 0; row < times.size(); ++row) trace.samples[row].mode = modes[row];
  }
  for (const auto& [name, column] : mapping.extras)
    trace.add_extra_column(name, source.numbers(column));

  if (mapping.resample_period_s)
    trace = resample(trace, uniform_times(times.front(), times.back(), *mapping.resample_period_s));

  const bool needs_plan = !setpoint1 || !setpoint2;
  if (needs_plan && !plan)
    throw InputError(
        mapping.file, 0, !setpoint1 ? "columns.xd1_x" : "columns.xd2_x",
        "the recording's set points are not mapped; map xd1_* and xd2_* or give a task file");
  if (plan) {
    for (TraceSample& s : trace.samples) {
      if (!setpoint1) s.setpoint1_m = plan->wam1.sample(s.time_s).position_m;
      if (!setpoint2) s.setpoint2_m = plan->wam2.sample(s.time_s).position_m;
      if (!mapping.command) s.command = plan->command_at(s.time_s);
    }
  }
  return trace;
}

}  // namespace handover
