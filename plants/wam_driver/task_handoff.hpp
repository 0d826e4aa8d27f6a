#pragma once
// The task from the trial's thread to the real-time control loop. The task executive may
// change the plan between samples; the loop must neither block nor allocate to see it. The
// trial publishes a copy; the loop takes the newest one at its next tick if the trial is not
// writing one just then (else it keeps the current plan for one more tick).
#include <memory>
#include <mutex>

#include "core/task.hpp"

namespace handover {

class TaskHandoff {
 public:
  explicit TaskHandoff(const Task& task);
  // Trial thread: copies `task` for the loop (allocates; may wait for the loop's swap).
  void publish(const Task& task);
  // Loop thread: the newest task it may use; never blocks, never allocates or frees.
  const Task& current() noexcept;

 private:
  std::mutex mutex_;
  std::unique_ptr<Task> current_;  // the loop's; only the loop touches it
  std::unique_ptr<Task> pending_;  // under mutex_
  bool fresh_ = false;             // under mutex_: pending_ is newer than current_
};

}  // namespace handover
