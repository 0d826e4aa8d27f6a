#pragma once
// The real WAM2 as a Plant, over libbarrett: Barrett's with -DHANDOVER_WITH_LIBBARRETT=ON, else
// the simulated WAM's (simulated_wam/). A thin adapter: libbarrett's 500 Hz loop (BarrettArm)
// runs WamTick, the simulated arm's controller on the WAM's joint readings, which records each
// reading in a WamRecorder; advancing publishes the task to the loop, sends the due hand
// commands, and waits for the loop to reach the time; a sample is wam2_sample of the latest
// reading. No true mode: a real arm has none. One trial at a time: there is one arm.
#include <atomic>
#include <memory>

#include "plants/plant.hpp"
#include "plants/wam_driver/barrett_arm.hpp"
#include "plants/wam_driver/wam_driver_config.hpp"
#include "robot/arm_model.hpp"
#include "robot/impedance_controller.hpp"

namespace handover {

// The extra column beside wam2_reading_columns(): control periods libbarrett's loop missed so
// far (a tick's index is the WAM clock's, so a missed period leaves a gap).
inline constexpr const char* kMissedTicksColumn = "missed_ticks";

class WamDriverPlant final : public Plant {
 public:
  // Connects to WAM2 (BarrettArm's constructor: zeroing prompt, Shift-activate, hand).
  explicit WamDriverPlant(WamDriverConfig config);

  std::string name() const override { return "wam"; }
  std::vector<std::string> extra_columns() const override;
  double sample_period_s() const { return config_.sample_period_s; }

 private:
  std::unique_ptr<PlantState> do_start(const Task& task,
                                       const TrialConditions& conditions) const override;
  void do_advance(PlantState& state, const Plan& plan, double time_s) const override;
  PlantSample do_sample(PlantState& state, const Plan& plan) const override;

  WamDriverConfig config_;
  ArmModel kinematics_;       // the trace's forward kinematics: the arm file
  ArmController controller_;  // WAM2's, the simulated arm's controller
  std::unique_ptr<BarrettArm> arm_;
  mutable std::atomic<bool> in_trial_{false};
};

}  // namespace handover
