#pragma once
// The plan from the trial's thread to the real-time control loop. The task executive may
// change it between samples; the loop must neither block nor allocate to see it. The
// trial publishes a copy; the loop takes the newest one at its next tick if the trial is not
// writing one just then (else it keeps the current plan for one more tick).
#include <memory>
#include <mutex>

#include "core/task.hpp"

namespace handover {

class PlanHandoff {
 public:
  explicit PlanHandoff(const Plan& plan);
  // Trial thread: copies `plan` for the loop (allocates; may wait for the loop's swap).
  void publish(const Plan& plan);
  // Loop thread: the newest plan it may use; never blocks, never allocates or frees.
  const Plan& current() noexcept;

 private:
  std::mutex mutex_;
  std::unique_ptr<Plan> current_;  // the loop's; only the loop touches it
  std::unique_ptr<Plan> pending_;  // under mutex_
  bool fresh_ = false;             // under mutex_: pending_ is newer than current_
};

}  // namespace handover
