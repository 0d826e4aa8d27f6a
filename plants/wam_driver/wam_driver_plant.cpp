#include "plants/wam_driver/wam_driver_plant.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "plants/wam_driver/plan_handoff.hpp"
#include "plants/wam_driver/wam_recording.hpp"
#include "plants/wam_driver/wam_tick.hpp"
#include "robot/reachability.hpp"

namespace handover {
namespace {

constexpr double kTimeTolerance_s = 1e-9;
constexpr auto kPollPeriod = std::chrono::milliseconds(1);

// One trial. Ending it, normally or by an error, hands the arm back to libbarrett's hold.
struct WamTrial final : PlantState {
  WamTrial(BarrettArm& barrett_arm, const Plan& plan, const WamDriverConfig& config,
           const ArmController& wam2_controller, std::atomic<bool>& in_trial)
      : arm(barrett_arm),
        handoff(plan),
        recorder(config.recorder_capacity(plan.duration_s)),
        controller(wam2_controller, config.control_period_s, handoff, recorder),
        busy(in_trial) {}
  ~WamTrial() override {
    try {
      arm.hold();
    } catch (const std::exception& error) {  // a destructor must not throw; the E-stop remains
      std::cerr << "wam plant: handing WAM2 back to libbarrett's hold failed: " << error.what()
                << '\n';
    }
    busy = false;
  }

  BarrettArm& arm;
  PlanHandoff handoff;
  WamRecorder recorder;
  WamTick controller;
  std::atomic<bool>& busy;
};

// Waits until the loop has recorded a reading at `time_s`; throws when it cannot.
void wait_for_reading(const WamTrial& trial, double time_s, double timeout_s) {
  const auto at = [&] { return " (waiting for " + std::to_string(time_s) + " s)"; };
  size_t seen = trial.recorder.size();
  auto last_progress = std::chrono::steady_clock::now();
  while (seen == 0 || trial.recorder[seen - 1].time_s < time_s - kTimeTolerance_s) {
    if (trial.recorder.overflowed())
      throw std::runtime_error("wam plant: the recorder is full" + at());
    if (!trial.arm.active())
      throw std::runtime_error("wam plant: WAM2 left active mode (E-stop or Shift-idle)" + at());
    std::this_thread::sleep_for(kPollPeriod);
    const auto now = std::chrono::steady_clock::now();
    if (trial.recorder.size() != seen) {
      seen = trial.recorder.size();
      last_progress = now;
    } else if (std::chrono::duration<double>(now - last_progress).count() > timeout_s) {
      throw std::runtime_error("wam plant: no reading from libbarrett's loop for " +
                               std::to_string(timeout_s) + " s" + at());
    }
  }
}

}  // namespace

WamDriverPlant::WamDriverPlant(WamDriverConfig config)
    : config_(std::move(config)),
      kinematics_(config_.wam2),
      controller_(config_.wam2, config_.controller),
      arm_(std::make_unique<BarrettArm>(config_.product_manager_config, config_.control_period_s,
                                        config_.hand)) {}

std::vector<std::string> WamDriverPlant::extra_columns() const {
  std::vector<std::string> columns = wam2_reading_columns();
  columns.push_back(kMissedTicksColumn);
  return columns;
}

std::unique_ptr<PlantState> WamDriverPlant::do_start(const Task& task,
                                                     const TrialConditions&) const {
  const SetPoint start = task.plan.wam2.sample(0.0);
  // Throws, before anything moves, when the start is out of reach.
  const JointVector initial = initial_joint_angles(kinematics_, start.position_m, start.q3_rad,
                                                   ReachabilityOptions{}.seed_rad);
  if (in_trial_.exchange(true)) throw std::logic_error("wam plant: one trial at a time");
  BarrettArm::Joints angles;
  Eigen::Map<JointVector>(angles.data()) = initial;
  arm_->move_to(angles, config_.approach_velocity_rad_per_s,
                config_.approach_acceleration_rad_per_s2);
  auto trial = std::make_unique<WamTrial>(*arm_, task.plan, config_, controller_, in_trial_);
  arm_->start(trial->controller);
  wait_for_reading(*trial, 0.0, config_.reading_timeout_s);
  return trial;
}

void WamDriverPlant::do_advance(PlantState& state, const Plan& plan, double time_s) const {
  auto& trial = static_cast<WamTrial&>(state);
  trial.handoff.publish(plan);  // the executive may have changed it
  if (arm_->has_hand())
    for (HandCommand command : wam2_hand_commands_due(plan, state.time_s, time_s))
      command == HandCommand::WAM2_CLOSE ? arm_->close_hand() : arm_->open_hand();
  wait_for_reading(trial, time_s, config_.reading_timeout_s);
}

PlantSample WamDriverPlant::do_sample(PlantState& state, const Plan& plan) const {
  const auto& trial = static_cast<const WamTrial&>(state);
  const std::optional<size_t> latest = trial.recorder.latest_index_at(state.time_s);
  if (!latest)
    throw std::logic_error("wam plant: no reading at " + std::to_string(state.time_s) + " s");
  const WamReading& reading = trial.recorder[*latest];
  PlantSample sample = wam2_sample(kinematics_, plan, reading);
  sample.sample.time_s = state.time_s;  // the row's time; the reading's is within a tick of it
  // Reading k is tick k unless the loop missed periods before it.
  const long tick = std::lround(reading.time_s / config_.control_period_s);
  sample.extras.push_back(static_cast<double>(tick - static_cast<long>(*latest)));
  return sample;
}

}  // namespace handover
