#pragma once
// What the real WAM driver records and how it becomes the trace schema, without libbarrett:
// the readings its 500 Hz loop takes, a fixed buffer the loop fills without locking or
// allocating, the trace sample of a reading, and the hand commands due between two samples.
// The simulated two-arm plant turns its own readings into samples through wam2_sample too.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "core/task.hpp"
#include "plants/arm/arm_model.hpp"
#include "plants/plant.hpp"

namespace handover {

// One control tick of an arm: what its encoders read and the torques its controller commanded.
struct WamReading {
  double time_s = 0.0;
  JointVector joint_angles_rad = JointVector::Zero();
  JointVector joint_rates_rad_per_s = JointVector::Zero();
  JointTorques torques_N_m = JointTorques::Zero();
};

// Extra columns of a WAM2 recording: q2_1..q2_4 (rad), tau2_1..tau2_4 (N·m).
std::vector<std::string> wam2_reading_columns();

// WAM2's trace sample from a reading: the endpoint and its velocity through `wam2`'s forward
// kinematics and position Jacobian (world frame), both set points and the hand command from
// the task at the reading's time, no true mode (a real arm has none), and the reading's joint
// angles and torques as the extras of wam2_reading_columns().
PlantSample wam2_sample(const ArmModel& wam2, const Task& task, const WamReading& reading);

// The hand commands for WAM2 (WAM2-OPEN, WAM2-CLOSE) whose windows open in [from_s, to_s): what
// the driver sends to the BarrettHand as it starts advancing from from_s to to_s.
std::vector<HandCommand> wam2_hand_commands_due(const Task& task, double from_s, double to_s);

// Readings pushed by the real-time loop and read by the trial's thread. push() neither locks
// nor allocates (one writer); readers see every reading pushed before the size they read.
class WamRecorder {
 public:
  explicit WamRecorder(size_t capacity);
  // False, and the reading is lost, when the buffer is full.
  bool push(const WamReading& reading) noexcept;
  size_t size() const noexcept { return size_.load(std::memory_order_acquire); }
  size_t capacity() const noexcept { return readings_.size(); }
  bool overflowed() const noexcept { return overflowed_.load(std::memory_order_acquire); }
  const WamReading& operator[](size_t index) const { return readings_[index]; }
  // The latest reading at or before `time_s` (within 1e-9 s), none if there is none yet.
  std::optional<WamReading> latest_at(double time_s) const;

 private:
  std::vector<WamReading> readings_;
  std::atomic<size_t> size_{0};
  std::atomic<bool> overflowed_{false};
};

}  // namespace handover
