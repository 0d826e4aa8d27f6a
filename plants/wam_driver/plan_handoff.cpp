#include "plants/wam_driver/plan_handoff.hpp"

namespace handover {

PlanHandoff::PlanHandoff(const Plan& plan) : slots_{plan, plan, plan} {}

void PlanHandoff::publish(const Plan& plan) {
  slots_[trial_slot_] = plan;  // the slot the loop gave back holds an old plan: overwritten here
  trial_slot_ = shared_.exchange(trial_slot_ | kFresh, std::memory_order_acq_rel) & ~kFresh;
}

const Plan& PlanHandoff::current() noexcept {
  if (shared_.load(std::memory_order_relaxed) & kFresh)
    loop_slot_ = shared_.exchange(loop_slot_, std::memory_order_acq_rel) & ~kFresh;
  return slots_[loop_slot_];
}

}  // namespace handover
