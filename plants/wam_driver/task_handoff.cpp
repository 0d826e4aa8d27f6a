#include "plants/wam_driver/task_handoff.hpp"

namespace handover {

TaskHandoff::TaskHandoff(const Task& task)
    : current_(std::make_unique<Task>(task)), pending_(std::make_unique<Task>(task)) {}

void TaskHandoff::publish(const Task& task) {
  const std::lock_guard lock(mutex_);
  *pending_ = task;  // the loop's old plan, swapped out, is overwritten here, not freed there
  fresh_ = true;
}

const Task& TaskHandoff::current() noexcept {
  if (mutex_.try_lock()) {
    if (fresh_) {
      current_.swap(pending_);
      fresh_ = false;
    }
    mutex_.unlock();
  }
  return *current_;
}

}  // namespace handover
