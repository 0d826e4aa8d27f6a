#pragma once
// The hand-over task (paper Sec. 5): both arms' set-point trajectories, the hand commands with
// their windows, and per scenario what each command does to WAM2's grasp mode.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/config_schema.hpp"
#include "core/modes.hpp"
#include "core/trajectory.hpp"

namespace handover {

struct CommandWindow {
  HandCommand command = HandCommand::WAM1_OPEN;
  double start_s = 0.0;
  double duration_s = 1.0;
  bool contains(double time_s) const;
};

// The mode a command leaves WAM2 in, by the mode it found: (command, from) → to.
class OutcomeTable {
 public:
  OutcomeTable();  // every command leaves every mode as it is
  GraspMode after(HandCommand command, GraspMode from) const;
  void set(HandCommand command, GraspMode from, GraspMode to);

 private:
  std::array<std::array<GraspMode, kGraspModeCount>, kHandCommandCount> table_;
};

// How the task decides after WAM2's exploratory pull-away (paper Sec. 5, step 7).
struct ExecutiveOptions {
  enum class Policy { scripted, estimate_driven };
  Policy policy = Policy::scripted;
  double decision_time_s = 46.0;       // end of the pull-away: WAM2 decides here
  double decision_timeout_s = 4.0;     // waits at most this long for a confident estimate
  double probability_threshold = 0.9;  // a mode this probable decides at once
  double release_duration_s = 1.0;     // WAM2-OPEN window when aborting
  double move_duration_s = 4.0;        // backing away after an abort or a failed grasp
  Eigen::Vector3d wam1_retreat_m = Eigen::Vector3d(0.35, 0.0, 0.45);
  Eigen::Vector3d wam2_retreat_m = Eigen::Vector3d(0.65, 0.0, 0.40);
};
std::string_view to_string(ExecutiveOptions::Policy policy);
// Parses "scripted" or "estimate-driven"; nullopt otherwise.
std::optional<ExecutiveOptions::Policy> parse_policy(std::string_view text);

// What the robot's software plans and may change during a trial (the task executive edits it
// ahead of the current time): both arms' set points, the hand commands, the decision rule.
struct Plan {
  Trajectory wam1{{Waypoint{}}};
  Trajectory wam2{{Waypoint{}}};
  std::vector<CommandWindow> commands;  // sorted by start time, windows disjoint
  double duration_s = 60.0;
  ExecutiveOptions executive;

  // The command whose window holds this time, if any.
  std::optional<HandCommand> command_at(double time_s) const;
  // The first time after `time_s` where a set point has a knot or a command window opens
  // (integrators stop there); +infinity if there is none.
  double next_breakpoint_after(double time_s) const;
};

// The ground truth of one scenario, which only plants read and nothing in the loop may change:
// what each command does to WAM2's grasp mode, and the mode at t = 0.
struct Scenario {
  std::string name;
  OutcomeTable outcomes;
  GraspMode initial_mode = GraspMode::empty;
};

// A task as one scenario runs it: the plan the robot starts from and the world it meets.
struct Task {
  Plan plan;
  Scenario scenario;
};

// A task file: the nominal task and named scenarios that alter outcomes or command times.
class TaskConfig {
 public:
  static TaskConfig load(const std::string& path);
  static TaskConfig parse(const std::string& yaml_text, const std::string& name);

  // The task as the named scenario runs it; throws listing the known names otherwise.
  Task task(const std::string& scenario) const;
  std::vector<std::string> scenario_names() const;

 private:
  struct ScenarioChanges {
    std::vector<std::array<int, 3>> outcomes;  // (command, from, to)
    std::map<int, double> command_start_s;     // command → new window start
  };
  std::string file_;
  Task nominal_;
  std::map<std::string, ScenarioChanges> scenarios_;
  std::vector<std::string> order_;
  friend class TaskConfigReader;
};

// The keys of a task file's `executive:` block, for the configuration reference.
std::vector<FieldDescription> executive_fields();

}  // namespace handover
