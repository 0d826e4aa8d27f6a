#include "core/task.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/config.hpp"

namespace handover {
namespace {

// Sample times are computed as k·Δt; this tolerance keeps a window from losing its first sample
// to rounding.
constexpr double kWindowTolerance_s = 1e-9;

Trajectory read_trajectory(const ConfigMap& arm) {
  std::vector<Waypoint> waypoints;
  for (const ConfigMap& item : arm.map_list("waypoints")) {
    Waypoint w;
    w.time_s = item.number("time_s", kNonNegative);
    w.position_m = item.vector3("position_m");
    w.q3_rad = item.number_or("q3_rad", 0.0, {-2.8, 2.8});
    item.reject_unknown_keys();
    if (!waypoints.empty() && w.time_s <= waypoints.back().time_s)
      throw item.error("time_s", "waypoint times must increase strictly");
    waypoints.push_back(w);
  }
  if (waypoints.empty()) throw arm.error("waypoints", "at least one waypoint is needed");
  arm.reject_unknown_keys();
  return Trajectory(std::move(waypoints));
}

HandCommand read_command(const ConfigMap& map, const std::string& key, const std::string& text) {
  auto command = parse_hand_command(text);
  if (!command)
    throw map.error(key, "unknown command '" + text + "'; expected one of " + hand_command_names());
  return *command;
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

ExecutiveOptions read_executive(const ConfigMap& map, double duration_s) {
  ExecutiveOptions e;
  const std::string policy = map.text_or("policy", "scripted");
  if (!parse_policy(policy))
    throw map.error("policy",
                    "unknown policy '" + policy + "'; expected scripted or estimate-driven");
  e.policy = *parse_policy(policy);
  e.decision_time_s = map.number_or("decision_time_s", e.decision_time_s, {0.0, duration_s});
  e.decision_timeout_s = map.number_or("decision_timeout_s", e.decision_timeout_s, kNonNegative);
  e.probability_threshold =
      map.number_or("probability_threshold", e.probability_threshold, {0.5, 1.0});
  e.release_duration_s = map.number_or("release_duration_s", e.release_duration_s, kPositive);
  e.move_duration_s = map.number_or("move_duration_s", e.move_duration_s, kPositive);
  if (map.has("wam1_retreat_m")) e.wam1_retreat_m = map.vector3("wam1_retreat_m");
  if (map.has("wam2_retreat_m")) e.wam2_retreat_m = map.vector3("wam2_retreat_m");
  map.reject_unknown_keys();
  return e;
}

}  // namespace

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
      CommandWindow window;
      window.command = read_command(item, "command", item.text("command"));
      window.start_s = item.number("start_s", {0.0, plan.duration_s});
      window.duration_s = item.number("duration_s", kPositive);
      item.reject_unknown_keys();
      plan.commands.push_back(window);
    }
    check_windows(root, "commands", plan.commands);
    if (root.has("executive"))
      plan.executive = read_executive(root.map("executive"), plan.duration_s);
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
