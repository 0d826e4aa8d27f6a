#pragma once
// The simulated WAM's libbarrett: systems::Wam<4>, the arm. Its joint position and velocity
// outputs carry each tick's reading; the reference signal it tracks gives the joint torques
// (plus gravity compensation when on); moveTo holds a joint position under libbarrett's joint
// PD (on the simulated WAM: only a nearby one before a reference is first tracked).
#include <cstddef>

#include "barrett/systems/abstract/system.h"
#include "barrett/systems/real_time_execution_manager.h"
#include "barrett/units.h"

namespace handover {
class SimulatedWam;
}

namespace barrett {
namespace systems {

template <size_t DOF>
class Wam;

template <>
class Wam<4> {
 public:
  BARRETT_UNITS_TYPEDEFS(4);

  Wam(handover::SimulatedWam& wam, ExecutionManager& executionManager);
  Wam(const Wam&) = delete;
  Wam& operator=(const Wam&) = delete;

  System::Output<jp_type> jpOutput;
  System::Output<jv_type> jvOutput;

  void trackReferenceSignal(System::Output<jt_type>& referenceSignal);
  jp_type getJointPositions() const;
  jv_type getJointVelocities() const;
  jt_type getJointTorques() const;  // what the pucks apply (after their saturation)
  void gravityCompensate(bool compensate = true);
  bool isGravityCompensated();
  void moveTo(const jp_type& destination, bool blocking = true, double velocity = 0.5,
              double acceleration = 0.5);
  bool moveIsDone() const;
  void idle();

  // The simulated WAM's call at each tick: the reading on jpOutput and jvOutput.
  void publish(const jp_type& angles, const jv_type& rates) {
    jp_value_->setValue(angles);
    jv_value_->setValue(rates);
  }

 private:
  handover::SimulatedWam& wam_;
  ExecutionManager& execution_manager_;
  System::Output<jp_type>::Value* jp_value_;
  System::Output<jv_type>::Value* jv_value_;
};

}  // namespace systems
}  // namespace barrett
