#include "plants/arm/two_arm_plant.hpp"

#include <cmath>
#include <optional>

#include "core/random.hpp"
#include "plants/arm/encoder_observation.hpp"
#include "plants/arm/two_arm_dynamics.hpp"
#include "plants/true_state.hpp"
#include "robot/reachability.hpp"

namespace handover {
namespace {

using namespace two_arm_state;

// Events closer than this are one event: CVODE cannot step across a shorter interval.
constexpr double kSimultaneous_s = 1e-9;

struct PendingOutcome {
  HandCommand command;
  double time_s;
};

const Trajectory& set_points(const Plan& plan, int arm) { return arm == 0 ? plan.wam1 : plan.wam2; }

struct TwoArmState final : PlantState {
  TwoArmState(const TwoArmPlantConfig& config, const TrialConditions& conditions)
      : dynamics({ArmModel(config.wam1), ArmModel(config.wam2)}, config, conditions.object_mass_kg),
        integrator(dynamics, kSize, config.integrator),
        controllers{ArmController(config.wam1, config.controller),
                    ArmController(config.wam2, config.controller)},
        noise(conditions.seed, conditions.trial, RandomPurpose::sensor_noise),
        timing(conditions.seed, conditions.trial, RandomPurpose::command_timing) {}

  TwoArmDynamics dynamics;  // declared before the integrator, which keeps a reference to it
  CvodeIntegrator integrator;
  std::array<ArmController, 2> controllers;
  RandomStream noise;
  RandomStream timing;
  std::array<JointVector, 2> encoder_offset_rad = {JointVector::Zero(), JointVector::Zero()};
  GraspMode mode = GraspMode::empty;
  size_t windows_scheduled = 0;
  std::optional<PendingOutcome> pending;
  Wam2Drive* wam2_drive = nullptr;  // WAM2's torques from outside, when set
  long next_tick = 0;               // control ticks at next_tick · period, never accumulated
};

JointVector measured_angles(const TwoArmState& s, int arm) {
  return encoder_angles(s.dynamics.arm(arm).parameters(),
                        s.integrator.state().segment<kArmJointCount>(kArmOffset[arm]),
                        s.encoder_offset_rad[arm]);
}

// Joint rates as the WAM's velocity filter delivers them: exact (no differencing noise).
JointVector measured_rates(const TwoArmState& s, int arm) {
  return s.integrator.state().segment<kArmJointCount>(kArmOffset[arm] + kArmJointCount);
}

void control_tick(TwoArmState& s, const Plan& plan, double t) {
  for (int arm = 0; arm < 2; ++arm)
    s.dynamics.torques_N_m[arm] =
        arm == 1 && s.wam2_drive
            ? s.wam2_drive->tick(t, measured_angles(s, arm), measured_rates(s, arm))
            : s.controllers[arm].tick(set_points(plan, arm), measured_angles(s, arm),
                                      measured_rates(s, arm), t);
}

Eigen::Vector3d initial_object_position(const Plan& plan, const TwoArmDynamics& dynamics,
                                        const Eigen::VectorXd& state) {
  for (int arm : {1, 0})
    if (arm == 1 ? dynamics.attachments.wam2 : dynamics.attachments.wam1)
      return dynamics.arm(arm).tool_position_m(state.segment<kArmJointCount>(kArmOffset[arm]));
  // Otherwise it waits on a support at the pick-up point: where WAM1 is sent to close its hand.
  for (const CommandWindow& window : plan.commands)
    if (window.command == HandCommand::WAM1_CLOSE)
      return plan.wam1.sample(window.start_s).position_m;
  return plan.wam1.sample(0.0).position_m;
}

}  // namespace

TwoArmPlant::TwoArmPlant(TwoArmPlantConfig config) : config_(std::move(config)) {}

std::vector<std::string> TwoArmPlant::extra_columns() const {
  std::vector<std::string> columns = wam2_reading_columns();
  columns.insert(columns.end(),
                 {"tau1_1", "tau1_2", "tau1_3", "tau1_4", "internal_force_N", "object_z_m"});
  columns.insert(columns.end(), true_state_columns().begin(), true_state_columns().end());
  return columns;
}

std::unique_ptr<PlantState> TwoArmPlant::do_start(const Task& task,
                                                  const TrialConditions& conditions) const {
  return start_trial(task, conditions, nullptr);
}

std::unique_ptr<PlantState> TwoArmPlant::start_driven(const Task& task,
                                                      const TrialConditions& conditions,
                                                      Wam2Drive& drive) const {
  auto state = start_trial(task, conditions, &drive);
  state->time_s = 0.0;
  state->scenario = task.scenario;
  return state;
}

void TwoArmPlant::step(PlantState& state, const Plan& plan, double time_s) const {
  do_advance(state, plan, time_s);
  state.time_s = time_s;
}

std::unique_ptr<PlantState> TwoArmPlant::start_trial(const Task& task,
                                                     const TrialConditions& conditions,
                                                     Wam2Drive* drive) const {
  const Plan& plan = task.plan;
  auto state = std::make_unique<TwoArmState>(config_, conditions);
  TwoArmState& s = *state;
  s.wam2_drive = drive;
  require_reachable_task(s.dynamics.arm(0), s.dynamics.arm(1), plan, conditions.object_mass_kg,
                         "arm plant",
                         "give it a task laid out for its arms (configs/task_arm.yaml)");
  RandomStream parameters(conditions.seed, conditions.trial, RandomPurpose::plant_parameters);
  for (JointVector& offset : s.encoder_offset_rad)
    for (int j = 0; j < kArmJointCount; ++j)
      offset(j) = parameters.normal(0.0, config_.effects.encoder_offset_sigma_rad);
  s.mode = task.scenario.initial_mode;
  s.dynamics.attachments = attachments_at_start(task.scenario.initial_mode);
  s.dynamics.on_support = !s.dynamics.attachments.any();
  // Both arms start at rest with their tools on their first set points (the controllers'
  // errors then settle in the first second).
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(kSize);
  for (int arm = 0; arm < 2; ++arm) {
    const CompoundSetPoint start = compound_set_point(set_points(plan, arm), 0.0);
    initial.segment<kArmJointCount>(kArmOffset[arm]) = initial_joint_angles(
        s.dynamics.arm(arm), start.position_m, start.q3_rad, ReachabilityOptions{}.seed_rad);
  }
  initial.segment<3>(kObjectPosition) = initial_object_position(plan, s.dynamics, initial);
  s.integrator.reset(0.0, initial);
  control_tick(s, plan, 0.0);
  s.next_tick = 1;
  return state;
}

// Stops at every control tick (torques change), command window opening (an outcome instant is
// drawn there) and grasp change. CVODE restarts after a grasp change or lift-off (the RHS
// changes form, and a released object is caught at rest: a jump in the state). Whether it also
// restarts at each tick is reset_at_control_ticks. A restart means a fresh order-1 start with
// small steps and a new Jacobian: measured over the 60 s transfer, 2.3 steps and 5.4 RHS
// evaluations per tick against 1.0 and 1.1 when carrying on. Carrying on is still
// error-controlled: each step ends exactly at the tick (CVodeSetStopTime), and the next step's
// error test sees the jump in q̈ that CVODE's history does not know (small: the held torques
// change by K Δx over one tick), and shortens the step if it matters. Trajectory knots need no
// stop: set points reach the plant only through the sampled controller.
void TwoArmPlant::do_advance(PlantState& plant_state, const Plan& plan, double time_s) const {
  auto& s = static_cast<TwoArmState&>(plant_state);
  const double period = config_.control_period_s;
  while (s.integrator.time_s() < time_s) {
    const double now = s.integrator.time_s();
    bool restart = false, caught = false;
    while (s.windows_scheduled < plan.commands.size() &&
           plan.commands[s.windows_scheduled].start_s <= now + kSimultaneous_s) {
      const CommandWindow& window = plan.commands[s.windows_scheduled++];
      const double instant =
          std::max(now, window.start_s + s.timing.uniform(0.0, window.duration_s));
      s.pending = PendingOutcome{window.command, instant};
    }
    if (s.pending && s.pending->time_s <= now + kSimultaneous_s) {
      s.mode = s.scenario.outcomes.after(s.pending->command, s.mode);
      const GraspAttachments before = s.dynamics.attachments;
      GraspAttachments& hands = s.dynamics.attachments;
      hands = attachments_after(s.pending->command, s.mode, before);
      s.pending.reset();
      if (hands.wam1 && !before.wam1) s.dynamics.closing_since_s[0] = now;
      if (hands.wam2 && !before.wam2) s.dynamics.closing_since_s[1] = now;
      // Let go by every hand, the object is caught at rest where it is.
      caught = !hands.any() && before.any();
      if (caught) s.dynamics.on_support = true;
      restart = hands != before;
    }
    if (s.next_tick * period <= now + kSimultaneous_s) {
      control_tick(s, plan, now);
      ++s.next_tick;
      restart = restart || config_.reset_at_control_ticks;
      // Lift-off is checked once a tick: the net force on the object is then still near zero.
      if (s.dynamics.lifts_off_support(now, s.integrator.state().data())) {
        s.dynamics.on_support = false;
        restart = true;
      }
    }
    if (restart) {
      Eigen::VectorXd state = s.integrator.state();
      if (caught) state.segment<3>(kObjectVelocity).setZero();
      s.integrator.reset(now, state);
    }
    double stop =
        std::min({time_s, s.next_tick * period, plan.next_breakpoint_after(now + kSimultaneous_s)});
    if (s.pending) stop = std::min(stop, s.pending->time_s);
    if (stop > time_s - kSimultaneous_s) stop = time_s;
    s.integrator.advance_to(stop);
  }
}

TwoArmSnapshot TwoArmPlant::snapshot(const PlantState& plant_state) const {
  const auto& s = static_cast<const TwoArmState&>(plant_state);
  const auto state = s.integrator.state();
  TwoArmSnapshot snapshot;
  for (int arm = 0; arm < 2; ++arm) {
    snapshot.joint_angles_rad[arm] = state.segment<kArmJointCount>(kArmOffset[arm]);
    snapshot.joint_rates_rad_per_s[arm] =
        state.segment<kArmJointCount>(kArmOffset[arm] + kArmJointCount);
    snapshot.torques_N_m[arm] = s.dynamics.torques_N_m[arm];
    snapshot.tool_position_m[arm] =
        s.dynamics.arm(arm).tool_position_m(snapshot.joint_angles_rad[arm]);
  }
  snapshot.object_position_m = state.segment<3>(kObjectPosition);
  snapshot.mode = s.mode;
  snapshot.attachments = s.dynamics.attachments;
  if (s.mode == GraspMode::both) {
    const auto forces = s.dynamics.grasp_forces_on_object_N(s.integrator.time_s(), state.data());
    snapshot.internal_force_N = 0.5 * (forces[0] - forces[1]).norm();
  }
  snapshot.integrator = s.integrator.statistics();
  return snapshot;
}

PlantSample TwoArmPlant::do_sample(PlantState& plant_state, const Plan& plan) const {
  auto& s = static_cast<TwoArmState&>(plant_state);
  const TwoArmSnapshot truth = snapshot(s);
  // WAM2's endpoint as its encoders see it, through the forward kinematics: the real driver's
  // sample of the same reading, plus the sensor noise.
  PlantSample out =
      wam2_sample(s.dynamics.arm(1), plan,
                  {s.time_s, measured_angles(s, 1), measured_rates(s, 1), truth.torques_N_m[1]});
  TraceSample& sample = out.sample;
  for (int i = 0; i < 3; ++i)
    sample.position_m[i] += s.noise.normal(0.0, config_.noise.position_sigma_m);
  for (int i = 0; i < 3; ++i)
    sample.velocity_m_per_s[i] += s.noise.normal(0.0, config_.noise.velocity_sigma_m_per_s);
  sample.mode = s.mode;
  for (int j = 0; j < kArmJointCount; ++j) out.extras.push_back(truth.torques_N_m[0](j));
  out.extras.push_back(truth.internal_force_N);
  out.extras.push_back(truth.object_position_m.z());
  append_true_state(truth.tool_position_m[1],
                    s.dynamics.arm(1).position_jacobian(truth.joint_angles_rad[1]) *
                        truth.joint_rates_rad_per_s[1],
                    out.extras);
  return out;
}

}  // namespace handover
