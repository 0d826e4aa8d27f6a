// The simulated libbarrett's definitions: each call goes to the simulated WAM.
#include <barrett/os.h>
#include <barrett/products/product_manager.h>
#include <barrett/systems.h>

#include "plants/wam_driver/simulated_wam/simulated_wam.hpp"

namespace barrett {

double highResolutionSystemTime() { return handover::SimulatedWam::clock_s(); }

SafetyModule::SafetyMode SafetyModule::getMode(bool) const { return wam_.safety_mode(); }

void Hand::initialize() const {}

void Hand::open(unsigned int, bool) const { wam_.hand(handover::HandCommand::WAM2_OPEN); }

void Hand::close(unsigned int, bool) const { wam_.hand(handover::HandCommand::WAM2_CLOSE); }

ProductManager::ProductManager(const char* configFile) {
  if (!configFile)
    throw std::runtime_error(
        "simulated libbarrett: the ProductManager needs a simulated WAM file "
        "(configs/simulated_wam.yaml) as its configuration; there is no default bus");
  wam_ = std::make_unique<handover::SimulatedWam>(handover::SimulatedWamConfig::load(configFile));
  safety_module_ = std::make_unique<SafetyModule>(*wam_);
}

// The simulated WAM's thread, which publishes to the arm, stops before the arm goes.
ProductManager::~ProductManager() {
  wam_.reset();
  wam4_.reset();
}

void ProductManager::waitForWam(bool) {}

bool ProductManager::foundWam4() const { return true; }

bool ProductManager::foundHand() const { return true; }

systems::RealTimeExecutionManager* ProductManager::getExecutionManager(double period_s, int) {
  if (!execution_manager_)
    execution_manager_ = std::make_unique<systems::RealTimeExecutionManager>(*wam_, period_s);
  return execution_manager_.get();
}

void ProductManager::startExecutionManager() {
  wam_->start_execution(getExecutionManager()->getPeriod());
}

systems::Wam<4>* ProductManager::getWam4(bool, const char*) {
  if (!wam4_) {
    wam4_ = std::make_unique<systems::Wam<4>>(*wam_, *getExecutionManager());
    startExecutionManager();
  }
  return wam4_.get();
}

Hand* ProductManager::getHand() {
  if (!hand_) hand_ = std::make_unique<Hand>(*wam_);
  return hand_.get();
}

SafetyModule* ProductManager::getSafetyModule() { return safety_module_.get(); }

namespace systems {

System::~System() = default;

void System::mandatoryCleanUp() {
  if (execution_manager_) execution_manager_->stopManaging(*this);
}

void ExecutionManager::stopManaging(System& system) {
  wam_.release(system);
  system.execution_manager_ = NULL;
}

Wam<4>::Wam(handover::SimulatedWam& wam, ExecutionManager& executionManager)
    : jpOutput(NULL, &jp_value_),
      jvOutput(NULL, &jv_value_),
      wam_(wam),
      execution_manager_(executionManager) {
  publish(wam.joint_angles(), wam.joint_rates());
  wam.attach(*this);
}

void Wam<4>::trackReferenceSignal(System::Output<jt_type>& referenceSignal) {
  if (System* system = referenceSignal.parentSystem()) execution_manager_.startManaging(*system);
  wam_.track(referenceSignal);
}

Wam<4>::jp_type Wam<4>::getJointPositions() const { return wam_.joint_angles(); }

Wam<4>::jv_type Wam<4>::getJointVelocities() const { return wam_.joint_rates(); }

Wam<4>::jt_type Wam<4>::getJointTorques() const { return wam_.applied_torques(); }

void Wam<4>::gravityCompensate(bool compensate) { wam_.gravity_compensate(compensate); }

bool Wam<4>::isGravityCompensated() { return wam_.gravity_compensated(); }

void Wam<4>::moveTo(const jp_type& destination, bool, double, double) { wam_.move_to(destination); }

bool Wam<4>::moveIsDone() const { return true; }

void Wam<4>::idle() { wam_.idle(); }

}  // namespace systems
}  // namespace barrett
