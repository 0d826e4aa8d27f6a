#include "core/task.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/config_schema.hpp"

namespace handover {
namespace {

// Sample times are computed as k·Δt; this tolerance keeps a window from losing its first sample
// to rounding.
constexpr double kWindowTolerance_s = 1e-9;

HandCommand read_command(const ConfigMap& map, const std::string& key, const std::string& text) {
  auto command = parse_hand_command(text);
  if (!command)
    throw map.error(key, "unknown command '" + text + "'; expected one of " + hand_command_names());
  return *command;
}

const ConfigSchema<Waypoint>& waypoint_schema() {
  static const ConfigSchema<Waypoint> schema{
      field("time_s", &Waypoint::time_s, kNonNegative),
      field("position_m", &Waypoint::position_m),
      field("q3_rad", &Waypoint::q3_rad, Presence::kOptional, {-2.8, 2.8}),
  };
  return schema;
}

Trajectory read_trajectory(const ConfigMap& arm) {
  std::vector<Waypoint> waypoints;
  for (const ConfigMap& item : arm.map_list("waypoints")) {
    const Waypoint w = waypoint_schema().read(item);
    if (!waypoints.empty() && w.time_s <= waypoints.back().time_s)
      throw item.error("time_s", "waypoint times must increase strictly");
    waypoints.push_back(w);
  }
  if (waypoints.empty()) throw arm.error("waypoints", "at least one waypoint is needed");
  arm.reject_unknown_keys();
  return Trajectory(std::move(waypoints));
}

// Windows and the decision time must also lie within the task's duration (checked by the
// reader, which knows it).
const ConfigSchema<CommandWindow>& command_window_schema() {
  using W = CommandWindow;
  static const ConfigSchema<W> schema{
      custom<W>(describe_field("command", "name", Presence::kRequired, hand_command_names()),
                [](const ConfigMap& map, W& window) {
                  window.command = read_command(map, "command", map.text("command"));
                }),
      field("start_s", &W::start_s, kNonNegative),
      field("duration_s", &W::duration_s, kPositive),
  };
  return schema;
}

const ConfigSchema<ExecutiveOptions>& executive_schema() {
  using E = ExecutiveOptions;
  static const ConfigSchema<E> schema{
      choice("policy", &E::policy,
             {{"scripted", E::Policy::scripted}, {"estimate-driven", E::Policy::estimate_driven}},
             Presence::kOptional),
      field("decision_time_s", &E::decision_time_s, Presence::kOptional, kNonNegative),
      field("decision_timeout_s", &E::decision_timeout_s, Presence::kOptional, kNonNegative),
      field("probability_threshold", &E::probability_threshold, Presence::kOptional, {0.5, 1.0}),
      field("release_duration_s", &E::release_duration_s, Presence::kOptional, kPositive),
      field("move_duration_s", &E::move_duration_s, Presence::kOptional, kPositive),
      field("wam1_retreat_m", &E::wam1_retreat_m, Presence::kOptional),
      field("wam2_retreat_m", &E::wam2_retreat_m, Presence::kOptional),
  };
  return schema;
}

// A time in [0, duration_s] of the task.
void check_within(const ConfigMap& map, const std::string& key, double time_s, double duration_s) {
  if (time_s > duration_s)
    throw map.error(key, "value " + describe_value(time_s) + " outside the allowed range " +
                             describe_range({0.0, duration_s}));
}

GraspMode read_mode(const ConfigMap& map, const std::string& key, const std::string& text) {
  auto mode = parse_grasp_mode(text);
  if (!mode)
    throw map.error(key, "unknown mode '" + text + "'; expected one of " + grasp_mode_names());
  return *mode;
}

// outcomes: {COMMAND: {from_mode: to_mode, ...}, ...}
std::vector<std::array<int, 3>> read_outcomes(const ConfigMap& outcomes) {
  std::vector<std::array<int, 3>> entries;
  for (const std::string& command_name : outcomes.keys()) {
    HandCommand command = read_command(outcomes, command_name, command_name);
    ConfigMap row = outcomes.map(command_name);
    for (const std::string& from_name : row.keys()) {
      GraspMode from = read_mode(row, from_name, from_name);
      GraspMode to = read_mode(row, from_name, row.text(from_name));
      entries.push_back({static_cast<int>(command), static_cast<int>(from), static_cast<int>(to)});
    }
  }
  return entries;
}

void apply_outcomes(OutcomeTable& table, const std::vector<std::array<int, 3>>& entries) {
  for (const auto& [command, from, to] : entries)
    table.set(static_cast<HandCommand>(command), static_cast<GraspMode>(from),
              static_cast<GraspMode>(to));
}

void check_windows(const ConfigMap& where, const std::string& key,
                   std::vector<CommandWindow>& windows) {
  std::sort(windows.begin(), windows.end(),
            [](const CommandWindow& a, const CommandWindow& b) { return a.start_s < b.start_s; });
  for (size_t i = 1; i < windows.size(); ++i)
    if (windows[i].start_s < windows[i - 1].start_s + windows[i - 1].duration_s)
      throw where.error(
          key, "command windows overlap: " + std::string(to_string(windows[i - 1].command)) +
                   " and " + std::string(to_string(windows[i].command)));
}

}  // namespace

std::vector<FieldDescription> executive_fields() { return executive_schema().fields(); }

std::string_view to_string(ExecutiveOptions::Policy policy) {
  return policy == ExecutiveOptions::Policy::scripted ? "scripted" : "estimate-driven";
}

std::optional<ExecutiveOptions::Policy> parse_policy(std::string_view text) {
  if (text == "scripted") return ExecutiveOptions::Policy::scripted;
  if (text == "estimate-driven") return ExecutiveOptions::Policy::estimate_driven;
  return std::nullopt;
}

bool CommandWindow::contains(double time_s) const {
  return time_s >= start_s - kWindowTolerance_s &&
         time_s < start_s + duration_s - kWindowTolerance_s;
}

OutcomeTable::OutcomeTable() {
  for (auto& row : table_)
    for (int from = 0; from < kGraspModeCount; ++from) row[from] = static_cast<GraspMode>(from);
}

GraspMode OutcomeTable::after(HandCommand command, GraspMode from) const {
  return table_[static_cast<int>(command)][static_cast<int>(from)];
}

void OutcomeTable::set(HandCommand command, GraspMode from, GraspMode to) {
  table_[static_cast<int>(command)][static_cast<int>(from)] = to;
}

std::optional<HandCommand> Plan::command_at(double time_s) const {
  for (const CommandWindow& window : commands)
    if (window.contains(time_s)) return window.command;
  return std::nullopt;
}

double Plan::next_breakpoint_after(double time_s) const {
  double next = std::numeric_limits<double>::infinity();
  auto consider = [&](double t) {
    if (t > time_s && t < next) next = t;
  };
  for (const Trajectory* arm : {&wam1, &wam2})
    for (const Waypoint& w : arm->waypoints()) consider(w.time_s);
  for (const CommandWindow& window : commands) consider(window.start_s);
  return next;
}

class TaskConfigReader {
 public:
  static TaskConfig read(const ConfigMap& root) {
    TaskConfig config;
    config.file_ = root.file();
    Plan& plan = config.nominal_.plan;
    plan.duration_s = root.number("duration_s", kPositive);
    config.nominal_.scenario.initial_mode =
        read_mode(root, "initial_mode", root.text_or("initial_mode", "empty"));
    plan.wam1 = read_trajectory(root.map("wam1"));
    plan.wam2 = read_trajectory(root.map("wam2"));
    for (const ConfigMap& item : root.map_list("commands")) {
      plan.commands.push_back(command_window_schema().read(item));
      check_within(item, "start_s", plan.commands.back().start_s, plan.duration_s);
    }
    check_windows(root, "commands", plan.commands);
    if (root.has("executive")) {
      const ConfigMap executive = root.map("executive");
      executive_schema().read_into(executive, plan.executive);
      check_within(executive, "decision_time_s", plan.executive.decision_time_s, plan.duration_s);
    }
    apply_outcomes(config.nominal_.scenario.outcomes, read_outcomes(root.map("outcomes")));

    ConfigMap scenarios = root.map("scenarios");
    for (const std::string& name : scenarios.keys()) {
      ConfigMap item = scenarios.map(name);
      TaskConfig::ScenarioChanges changes;
      if (item.has("outcomes")) changes.outcomes = read_outcomes(item.map("outcomes"));
      if (item.has("command_start_s")) {
        ConfigMap starts = item.map("command_start_s");
        for (const std::string& command_name : starts.keys()) {
          HandCommand command = read_command(starts, command_name, command_name);
          changes.command_start_s[static_cast<int>(command)] =
              starts.number(command_name, {0.0, plan.duration_s});
        }
      }
      item.reject_unknown_keys();
      config.scenarios_[name] = changes;
      config.order_.push_back(name);
      // Validate the scenario's windows now, not when a trial first asks for them.
      std::vector<CommandWindow> windows = config.task(name).plan.commands;
      check_windows(item, "command_start_s", windows);
    }
    if (config.order_.empty()) throw root.error("scenarios", "at least one scenario is needed");
    root.reject_unknown_keys();
    return config;
  }
};

TaskConfig TaskConfig::load(const std::string& path) {
  return TaskConfigReader::read(ConfigMap::load_file(path));
}

TaskConfig TaskConfig::parse(const std::string& yaml_text, const std::string& name) {
  return TaskConfigReader::read(ConfigMap::load_text(yaml_text, name));
}

Task TaskConfig::task(const std::string& scenario) const {
  auto found = scenarios_.find(scenario);
  if (found == scenarios_.end()) {
    std::string known;
    for (const std::string& name : order_) known += (known.empty() ? "" : ", ") + name;
    throw InputError(file_, 0, "scenario", "unknown scenario '" + scenario + "'; known: " + known);
  }
  Task task = nominal_;
  task.scenario.name = scenario;
  apply_outcomes(task.scenario.outcomes, found->second.outcomes);
  std::vector<CommandWindow>& commands = task.plan.commands;
  for (CommandWindow& window : commands) {
    auto start = found->second.command_start_s.find(static_cast<int>(window.command));
    if (start != found->second.command_start_s.end()) window.start_s = start->second;
  }
  std::sort(commands.begin(), commands.end(),
            [](const CommandWindow& a, const CommandWindow& b) { return a.start_s < b.start_s; });
  return task;
}

std::vector<std::string> TaskConfig::scenario_names() const { return order_; }

}  // namespace handover
