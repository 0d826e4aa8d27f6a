#pragma once
// What the real WAM driver records, without libbarrett: a fixed buffer of readings that its
// 500 Hz loop fills without locking or allocating, and the hand commands due between two
// samples. A reading becomes a trace row through wam2_sample (plants/arm/encoder_observation.hpp),
// the function the simulated two-arm plant uses too.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "core/task.hpp"
#include "plants/arm/encoder_observation.hpp"
#include "robot/arm_model.hpp"

namespace handover {

// The hand commands for WAM2 (WAM2-OPEN, WAM2-CLOSE) whose windows open in [from_s, to_s): what
// the driver sends to the BarrettHand as it starts advancing from from_s to to_s.
std::vector<HandCommand> wam2_hand_commands_due(const Plan& plan, double from_s, double to_s);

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
  // Its index.
  std::optional<size_t> latest_index_at(double time_s) const;

 private:
  std::vector<WamReading> readings_;
  std::atomic<size_t> size_{0};
  std::atomic<bool> overflowed_{false};
};

}  // namespace handover
