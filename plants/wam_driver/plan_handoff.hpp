#pragma once
// The plan from the trial's thread to the real-time control loop. The task executive may
// change it between samples; the loop must neither block, lock nor allocate to see it. A
// triple buffer: the trial copies the plan into its own slot and swaps that slot with the
// shared one; the loop, at its next tick, swaps its slot with the shared one if that is newer.
// Each side only ever touches the slot it holds, and the swaps are single atomic exchanges.
#include <array>
#include <atomic>

#include "core/task.hpp"

namespace handover {

class PlanHandoff {
 public:
  explicit PlanHandoff(const Plan& plan);
  // Trial thread: copies `plan` for the loop (allocates; never waits).
  void publish(const Plan& plan);
  // Loop thread: the newest plan published; never blocks, locks, allocates or frees.
  const Plan& current() noexcept;

 private:
  static constexpr unsigned kFresh = 4;  // flag on the shared slot's index: not yet taken
  std::array<Plan, 3> slots_;
  unsigned trial_slot_ = 0;          // the trial thread's
  std::atomic<unsigned> shared_{1};  // slot index, | kFresh when newer than the loop's
  unsigned loop_slot_ = 2;           // the loop's
};

}  // namespace handover
