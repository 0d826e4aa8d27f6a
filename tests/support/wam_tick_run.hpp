#pragma once
// Test support: the real WAM driver's tick as it runs the shipped transfer task (WAM2's arm
// file and controller, 500 Hz), fed readings near the task's start pose, for the tick's
// real-time tests and its benchmark.
#include <cmath>
#include <string>

#include "plants/wam_driver/wam_tick.hpp"
#include "robot/reachability.hpp"

namespace handover::testing {

class WamTickRun {
 public:
  static constexpr double kPeriod_s = 0.002;

  explicit WamTickRun(const std::string& config_dir)
      : arm_(load_wam4_parameters(config_dir + "/arm_wam2.yaml")),
        controller_(arm_,
                    load_impedance_controller_config(config_dir + "/impedance_controller.yaml")),
        task_(TaskConfig::load(config_dir + "/task.yaml").task("transfer")),
        ticks_(std::lround(task_.plan.duration_s / kPeriod_s)) {
    const SetPoint start = task_.plan.wam2.sample(0.0);
    start_rad_ = initial_joint_angles(ArmModel(arm_), start.position_m, start.q3_rad,
                                      ReachabilityOptions{}.seed_rad);
  }

  const ArmController& controller() const { return controller_; }
  const Task& task() const { return task_; }
  long ticks() const { return ticks_; }
  // Tick k's reading: the start pose, wobbling by 0.1 mrad, at constant rates.
  void reading(long k, BarrettArm::Joints& angles, BarrettArm::Joints& rates) const {
    Eigen::Map<JointVector>(angles.data()) =
        start_rad_ + JointVector::Constant(1e-4 * std::sin(0.01 * static_cast<double>(k)));
    rates = {0.01, -0.02, 0.03, 0.0};
  }

 private:
  Wam4Parameters arm_;
  ArmController controller_;
  Task task_;
  long ticks_;
  JointVector start_rad_;
};

}  // namespace handover::testing
