#pragma once
// The simulated WAM's libbarrett: the execution manager, whose thread is the simulated WAM's
// (handover::SimulatedWam runs a managed system once a period of simulated time).
#include "barrett/systems/abstract/system.h"

namespace handover {
class SimulatedWam;
}

namespace barrett {
namespace systems {

class ExecutionManager {
 public:
  ExecutionManager(handover::SimulatedWam& wam, double period_s) : wam_(wam), period_s_(period_s) {}
  virtual ~ExecutionManager() = default;
  double getPeriod() const { return period_s_; }
  // The simulated WAM's calls: a system it runs from now on, or no longer.
  void startManaging(System& system) { system.execution_manager_ = this; }
  void stopManaging(System& system);

 private:
  handover::SimulatedWam& wam_;
  double period_s_;
};

class RealTimeExecutionManager : public ExecutionManager {
 public:
  using ExecutionManager::ExecutionManager;
};

}  // namespace systems
}  // namespace barrett
