#include "plants/bullet/bullet_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/random.hpp"
#include "plants/arm/encoder_observation.hpp"
#include "plants/bullet/contact_mode.hpp"
#include "plants/bullet/transfer_outcome.hpp"
#include "plants/true_state.hpp"
#include "robot/impedance_controller.hpp"
#include "robot/reachability.hpp"

namespace handover {
namespace {

constexpr double kSimultaneous_s = 1e-9;

const Trajectory& set_points(const Plan& plan, int arm) { return arm == 0 ? plan.wam1 : plan.wam2; }

// A hand's pads: shut or open since when (the target travels at open_gap / 2 per closing time).
struct PadDrive {
  bool shut = false;
  double since_s = -1e9;
};

// A hand command the hand acts on at `time_s`, an instant inside its window.
struct Actuation {
  int hand = 0;
  bool shut = false;
  double time_s = 0.0;
};

struct BulletState final : PlantState {
  BulletState(const BulletPlantConfig& config, const TrialConditions& conditions)
      : scene(config.physics),
        models{ArmModel(config.arms.wam1), ArmModel(config.arms.wam2)},
        controllers{ArmController(config.arms.wam1, config.arms.controller),
                    ArmController(config.arms.wam2, config.arms.controller)},
        noise(conditions.seed, conditions.trial, RandomPurpose::sensor_noise),
        reader(config.contact_mode, GraspMode::empty),
        timing(conditions.seed, conditions.trial, RandomPurpose::command_timing) {}

  BulletScene scene;
  std::array<ArmModel, 2> models;  // the plant's own (forward kinematics)
  std::array<ArmController, 2> controllers;
  RandomStream noise;
  ContactModeReader reader;
  BulletTrialPhysics physics;
  RandomStream timing;
  std::array<PadDrive, 2> pads;
  size_t windows_opened = 0;
  std::vector<Actuation> due;  // hand commands drawn but not yet acted on
  long ticks = 0;              // control ticks done: the scene is at ticks · period
};

JointVector measured_angles(const BulletState& s, int arm) {
  return encoder_angles(s.models[arm].parameters(), s.scene.joint_angles_rad(arm),
                        s.physics.encoder_offset_rad[arm]);
}

// Where the object waits: on a table at WAM1's set point where it is sent to close its hand,
// upright, its faces square to that hand's pads (the tool's y axis, horizontal at q3 = 0).
Eigen::Isometry3d pick_up_pose(const Plan& plan, const ArmModel& wam1) {
  const CommandWindow* close = nullptr;
  for (const CommandWindow& window : plan.commands)
    if (window.command == HandCommand::WAM1_CLOSE && !close) close = &window;
  if (!close)
    throw std::invalid_argument("bullet plant: the task has no WAM1-CLOSE to pick up the object");
  const CompoundSetPoint at = compound_set_point(plan.wam1, close->start_s);
  const JointVector q =
      initial_joint_angles(wam1, at.position_m, at.q3_rad, ReachabilityOptions{}.seed_rad);
  const Eigen::Vector3d pad_axis = wam1.tool_orientation(q) * Eigen::Vector3d::UnitY();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::AngleAxisd(std::atan2(pad_axis.y(), pad_axis.x()) - M_PI / 2, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  pose.translation() = at.position_m;
  return pose;
}

// As each window opens, the hand is given its command at an instant drawn uniformly over the
// part of the window that leaves the hand its closing time inside it: the grasp (or release)
// happens within the window, at a step nobody knows in advance, as the PHA model assumes.
void issue_commands(BulletState& s, const Plan& plan, double closing_time_s, double now) {
  while (s.windows_opened < plan.commands.size() &&
         plan.commands[s.windows_opened].start_s <= now + kSimultaneous_s) {
    const CommandWindow& window = plan.commands[s.windows_opened++];
    const double latest = std::max(window.duration_s - closing_time_s, 0.0);
    s.due.push_back({commanded_hand(window.command), shuts_hand(window.command),
                     std::max(now, window.start_s + s.timing.uniform(0.0, latest))});
  }
  for (auto it = s.due.begin(); it != s.due.end();) {
    if (it->time_s > now + kSimultaneous_s) {
      ++it;
      continue;
    }
    const bool stuck = it->hand == 0 && !it->shut && s.physics.wam1_stuck_closed;
    if (!stuck && s.pads[it->hand].shut != it->shut) s.pads[it->hand] = {it->shut, now};
    it = s.due.erase(it);
  }
}

void drive_pads(BulletState& s, const BulletHandConfig& hand, double now) {
  const double travel = 0.5 * hand.pads.open_gap_m;
  const double rate = travel / hand.closing_time_s;
  for (int h = 0; h < 2; ++h) {
    const double progress = std::clamp((now - s.pads[h].since_s) / hand.closing_time_s, 0.0, 1.0);
    const bool moving = progress < 1.0;
    const double closure = s.pads[h].shut ? progress * travel : (1.0 - progress) * travel;
    s.scene.set_pad_target(h, closure, moving ? (s.pads[h].shut ? rate : -rate) : 0.0);
  }
}

}  // namespace

BulletPlant::BulletPlant(BulletPlantConfig config) : config_(std::move(config)) {}

std::vector<std::string> BulletPlant::extra_columns() const {
  std::vector<std::string> columns = {"wam1_normal_force_N", "wam2_normal_force_N",
                                      "object_x_m",          "object_y_m",
                                      "object_z_m",          "object_qw",
                                      "object_qx",           "object_qy",
                                      "object_qz",           "wam2_encoder_error_m",
                                      "wam1_friction",       "wam2_friction",
                                      "wam1_grip_force_N",   "wam2_grip_force_N",
                                      "object_mass_kg",      "wam1_stuck_closed",
                                      "wam1_pads_shut",      "wam2_pads_shut",
                                      kWam1HoldsColumn};
  columns.insert(columns.end(), true_state_columns().begin(), true_state_columns().end());
  return columns;
}

std::optional<TransferOutcome> BulletPlant::physical_outcome(const Trace& trace) const {
  return transfer_outcome(trace, config_.physics.gravity_m_per_s2,
                          config_.contact_mode.normal_force_threshold_N);
}

BulletTrialPhysics BulletPlant::trial_physics(const Scenario& scenario,
                                              const TrialConditions& conditions) const {
  const BulletRandomisation& r = config_.randomisation;
  RandomStream draw(conditions.seed, conditions.trial, RandomPurpose::plant_parameters);
  BulletTrialPhysics physics;
  for (JointVector& offset : physics.encoder_offset_rad)
    for (int j = 0; j < kArmJointCount; ++j)
      offset(j) = draw.normal(0.0, r.encoder_offset_sigma_rad);
  for (double& mu : physics.friction) mu = draw.uniform(r.friction_low, r.friction_high);
  for (double& force : physics.grip_force_N)
    force = draw.uniform(r.grip_force_low_N, r.grip_force_high_N);
  physics.object_mass_kg =
      conditions.object_mass_kg * draw.uniform(r.mass_scale_low, r.mass_scale_high);
  const auto cause = config_.scenarios.find(scenario.name);
  if (cause != config_.scenarios.end()) {
    physics.encoder_offset_rad[1] += cause->second.wam2_encoder_offset_rad;
    physics.wam1_stuck_closed = cause->second.wam1_stuck_closed;
    if (cause->second.wam2_grip_force_N > 0.0)
      physics.grip_force_N[1] = cause->second.wam2_grip_force_N;
  }
  return physics;
}

std::unique_ptr<PlantState> BulletPlant::do_start(const Task& task,
                                                  const TrialConditions& conditions) const {
  const Plan& plan = task.plan;
  if (!(conditions.object_mass_kg > 0.0))
    throw std::invalid_argument("bullet plant: the object needs a positive mass (a rigid body)");
  if (task.scenario.initial_mode != GraspMode::empty)
    throw std::invalid_argument(
        "bullet plant: the object starts on its table, so the task's "
        "initial_mode must be empty");
  auto state = std::make_unique<BulletState>(config_, conditions);
  BulletState& s = *state;
  require_reachable_task(s.models[0], s.models[1], plan, conditions.object_mass_kg, "bullet plant",
                         "give it a task laid out for its arms (configs/task_bullet.yaml)");
  s.physics = trial_physics(task.scenario, conditions);
  for (int arm = 0; arm < 2; ++arm) {
    const CompoundSetPoint start = compound_set_point(set_points(plan, arm), 0.0);
    const JointVector q = initial_joint_angles(s.models[arm], start.position_m, start.q3_rad,
                                               ReachabilityOptions{}.seed_rad);
    HandSettings hand = config_.hand.pads;
    hand.friction = s.physics.friction[arm];
    hand.grip_force_N = s.physics.grip_force_N[arm];
    s.scene.add_arm(arm == 0 ? config_.arms.wam1 : config_.arms.wam2, hand, q);
  }
  ObjectSettings object = config_.object;
  object.mass_kg = s.physics.object_mass_kg;
  const Eigen::Isometry3d pose = pick_up_pose(plan, s.models[0]);
  s.scene.add_object(pose, object);
  const double table_top_z = pose.translation().z() - object.half_extents_m.z();
  s.scene.add_support(pose.translation() - object.half_extents_m.z() * Eigen::Vector3d::UnitZ(),
                      Eigen::Vector3d(0.08, 0.08, 0.5 * table_top_z), config_.support_friction);
  s.scene.add_support(Eigen::Vector3d::Zero(), Eigen::Vector3d(3.0, 3.0, 0.05),
                      config_.support_friction);  // the floor
  for (int arm = 0; arm < 2; ++arm)
    s.scene.set_joint_torques(
        arm, s.controllers[arm].tick(set_points(plan, arm), measured_angles(s, arm),
                                     s.scene.joint_rates_rad_per_s(arm), 0.0));
  return state;
}

void BulletPlant::do_advance(PlantState& plant_state, const Plan& plan, double time_s) const {
  auto& s = static_cast<BulletState&>(plant_state);
  const double period = config_.arms.control_period_s;
  const int steps_per_tick = static_cast<int>(std::lround(period / config_.physics.time_step_s));
  while ((s.ticks + 1) * period <= time_s + kSimultaneous_s) {
    const double now = s.ticks * period;
    issue_commands(s, plan, config_.hand.closing_time_s, now);
    drive_pads(s, config_.hand, now);
    for (int arm = 0; arm < 2; ++arm)
      s.scene.set_joint_torques(
          arm, s.controllers[arm].tick(set_points(plan, arm), measured_angles(s, arm),
                                       s.scene.joint_rates_rad_per_s(arm), now));
    for (int k = 0; k < steps_per_tick; ++k) s.scene.step();
    ++s.ticks;
    s.reader.update(s.ticks * period, s.scene.normal_force_on_object_N(0),
                    s.scene.normal_force_on_object_N(1));
  }
}

BulletSnapshot BulletPlant::snapshot(const PlantState& plant_state) const {
  const auto& s = static_cast<const BulletState&>(plant_state);
  BulletSnapshot snapshot;
  for (int arm = 0; arm < 2; ++arm) {
    snapshot.joint_angles_rad[arm] = s.scene.joint_angles_rad(arm);
    snapshot.tool_position_m[arm] = s.scene.tool_pose(arm).translation();
    snapshot.normal_force_N[arm] = s.scene.normal_force_on_object_N(arm);
  }
  snapshot.object_pose = s.scene.object_pose();
  snapshot.mode = s.reader.mode();
  snapshot.physics = s.physics;
  return snapshot;
}

BulletView BulletPlant::view(const PlantState& plant_state) const {
  const auto& s = static_cast<const BulletState&>(plant_state);
  BulletView view;
  view.time_s = s.time_s;
  view.mode = s.reader.mode();
  view.boxes = s.scene.boxes();
  for (int arm = 0; arm < 2; ++arm) view.arm_chains_m[arm] = s.scene.chain_m(arm);
  return view;
}

PlantSample BulletPlant::do_sample(PlantState& plant_state, const Plan& plan) const {
  auto& s = static_cast<BulletState&>(plant_state);
  const BulletSnapshot truth = snapshot(s);
  const JointVector angles = measured_angles(s, 1);
  PlantSample out;
  out.sample = encoder_trace_sample(s.models[1], angles, s.scene.joint_rates_rad_per_s(1),
                                    config_.arms.noise, s.noise, plan, s.time_s,
                                    s.ticks * config_.arms.control_period_s, truth.mode);
  const Eigen::Quaterniond q(truth.object_pose.linear());
  const Eigen::Vector3d p = truth.object_pose.translation();
  const BulletTrialPhysics& physics = s.physics;
  out.extras = {
      truth.normal_force_N[0],
      truth.normal_force_N[1],
      p.x(),
      p.y(),
      p.z(),
      q.w(),
      q.x(),
      q.y(),
      q.z(),
      (s.models[1].tool_position_m(angles) - truth.tool_position_m[1]).norm(),
      physics.friction[0],
      physics.friction[1],
      physics.grip_force_N[0],
      physics.grip_force_N[1],
      physics.object_mass_kg,
      physics.wam1_stuck_closed ? 1.0 : 0.0,
      s.pads[0].shut ? 1.0 : 0.0,
      s.pads[1].shut ? 1.0 : 0.0,
      truth.normal_force_N[0] > config_.contact_mode.normal_force_threshold_N ? 1.0 : 0.0};
  append_true_state(
      truth.tool_position_m[1],
      s.models[1].position_jacobian(truth.joint_angles_rad[1]) * s.scene.joint_rates_rad_per_s(1),
      out.extras);
  return out;
}

}  // namespace handover
