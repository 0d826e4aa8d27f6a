#pragma once
// One tick of the real WAM driver, in libbarrett's real-time thread: the simulated arm's
// controller (ArmController::tick) on WAM2's reading, for the newest plan the trial published,
// and the reading recorded. It neither allocates nor locks (tests/plants/wam_driver/
// test_wam_tick.cpp counts both), so it is fit for libbarrett's 500 Hz loop.
#include "plants/wam_driver/barrett_arm.hpp"
#include "plants/wam_driver/plan_handoff.hpp"
#include "plants/wam_driver/wam_recording.hpp"
#include "robot/impedance_controller.hpp"

namespace handover {

class WamTick final : public BarrettArm::Controller {
 public:
  WamTick(const ArmController& controller, double period_s, PlanHandoff& plan,
          WamRecorder& recorder)
      : controller_(controller), period_s_(period_s), plan_(plan), recorder_(recorder) {}

  // Tick `index` is at index · period on the trial's clock.
  void tick(long index, const BarrettArm::Joints& angles, const BarrettArm::Joints& rates,
            BarrettArm::Joints& torques) noexcept override;

 private:
  const ArmController& controller_;
  const double period_s_;
  PlanHandoff& plan_;
  WamRecorder& recorder_;
};

}  // namespace handover
