#pragma once
// The simulated WAM's libbarrett: the safety module's mode.

namespace handover {
class SimulatedWam;
}

namespace barrett {

class SafetyModule {
 public:
  enum SafetyMode { IDLE, ACTIVE, ESTOP };
  explicit SafetyModule(handover::SimulatedWam& wam) : wam_(wam) {}
  SafetyMode getMode(bool realtime = false) const;

 private:
  handover::SimulatedWam& wam_;
};

}  // namespace barrett
