#pragma once
// The simulated WAM: the hardware behind the simulated libbarrett (barrett/, the subset of
// libbarrett's API that plants/wam_driver/barrett_arm.cpp uses). Its WAM2 is WAM2 of a two-arm
// plant trial on the task; WAM1 follows the task under its own controller, as a second arm on
// its own bus would. The execution manager's thread steps that world one control period at a
// time, paced at `real_time_factor` times the wall clock, and at each tick hands WAM2's reading
// to the tracked reference signal (the driver's controller) and applies its torques.
//
// The world starts, at the task's t = 0, when a reference signal is first tracked; before
// that the arm rests on the task's first WAM2 set point. Hand commands open a command window
// of the task's length at the simulated time they arrive, so the grasp follows the hand API,
// not the task's schedule. Faults (SimulatedWamFaults): dropped ticks, a stalled loop, puck
// torque saturation, a safety torque fault, an E-stop.
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "barrett/products/safety_module.h"
#include "barrett/systems/abstract/system.h"
#include "barrett/systems/wam.h"
#include "plants/arm/two_arm_plant.hpp"
#include "plants/wam_driver/simulated_wam/simulated_wam_config.hpp"

namespace handover {

class SimulatedWam final : public Wam2Drive {
 public:
  using TorqueOutput = barrett::systems::System::Output<barrett::systems::Wam<4>::jt_type>;

  // What the simulated hardware saw, for tests.
  struct Log {
    long ticks = 0;          // control ticks the world ran
    long dropped_ticks = 0;  // ticks the execution manager skipped (faults.dropped_ticks)
    long clipped_ticks = 0;  // ticks on which a puck clipped a torque
    std::vector<std::pair<HandCommand, double>> hand_commands;  // as received, simulated time
    std::optional<double> safety_fault_s;  // when the safety module left active mode
    bool held = false;  // moveTo after a controller had run: libbarrett's hold took over
  };

  explicit SimulatedWam(SimulatedWamConfig config);
  ~SimulatedWam() override;
  SimulatedWam(const SimulatedWam&) = delete;
  SimulatedWam& operator=(const SimulatedWam&) = delete;

  // The simulated WAM alive in this process (there is one bus), or none.
  static SimulatedWam* on_bus();
  // The simulated clock: the time of the tick in progress, or of the latest one.
  static double clock_s();

  // The simulated libbarrett's calls (barrett_api.cpp); each takes the bus lock.
  void attach(barrett::systems::Wam<4>& wam);
  void start_execution(double period_s);
  barrett::SafetyModule::SafetyMode safety_mode() const;
  void track(TorqueOutput& reference);
  void release(const barrett::systems::System& system);
  void gravity_compensate(bool on);
  bool gravity_compensated() const;
  void move_to(const JointVector& destination);
  void idle();
  void hand(HandCommand command);
  JointVector joint_angles() const;
  JointVector joint_rates() const;
  JointTorques applied_torques() const;

  Log log() const;

  // The world's control tick (Wam2Drive), with the bus lock held by the caller.
  JointTorques tick(double time_s, const JointVector& angles_rad,
                    const JointVector& rates_rad_per_s) override;

 private:
  void run();  // the execution manager's thread
  JointTorques controller_torques(double time_s, const JointVector& angles_rad,
                                  const JointVector& rates_rad_per_s);
  bool dropped(double time_s) const;

  const SimulatedWamConfig config_;
  const TwoArmPlant plant_;
  const ArmModel wam2_;  // the world's WAM2: libbarrett's calibrated gravity compensation
  Task world_task_;      // the task without WAM2's hand commands, which come through hand()
  std::vector<CommandWindow> wam2_windows_;  // the task's, for their lengths
  double period_s_ = 0.002;

  mutable std::mutex mutex_;         // the bus: every member below
  std::condition_variable started_;  // the world started, or stop_
  bool running_ = false;             // the world has started (a reference was tracked)
  std::unique_ptr<PlantState> world_;
  barrett::systems::Wam<4>* wam4_ = nullptr;
  TorqueOutput* reference_ = nullptr;
  long reference_ticks_ = 0;
  bool holding_ = false;
  bool gravity_ = true;
  JointVector hold_target_ = JointVector::Zero();
  JointVector angles_ = JointVector::Zero(), rates_ = JointVector::Zero();
  JointTorques applied_ = JointTorques::Zero();
  barrett::SafetyModule::SafetyMode safety_ = barrett::SafetyModule::ACTIVE;
  Log log_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace handover
