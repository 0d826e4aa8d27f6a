#include "plants/wam_driver/plan_handoff.hpp"

namespace handover {

PlanHandoff::PlanHandoff(const Plan& plan)
    : current_(std::make_unique<Plan>(plan)), pending_(std::make_unique<Plan>(plan)) {}

void PlanHandoff::publish(const Plan& plan) {
  const std::lock_guard lock(mutex_);
  *pending_ = plan;  // the loop's old plan, swapped out, is overwritten here, not freed there
  fresh_ = true;
}

const Plan& PlanHandoff::current() noexcept {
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
