// Compiled as C++14 against libbarrett (see barrett_arm.hpp); includes nothing else of the
// project.
#include "plants/wam_driver/barrett_arm.hpp"

#include <barrett/os.h>
#include <barrett/products/product_manager.h>
#include <barrett/systems.h>
#include <barrett/units.h>

#include <cmath>
#include <stdexcept>

namespace handover {
namespace {

BARRETT_UNITS_TYPEDEFS(4);

BarrettArm::Joints to_joints(const Eigen::Matrix<double, 4, 1>& v) {
  return {v[0], v[1], v[2], v[3]};
}

// The controller as a libbarrett System between the WAM's joint outputs and its torque input.
// A tick's index is the WAM clock's periods since the first: a period the execution manager
// missed leaves a gap in the indices instead of slowing the trial's clock.
class TickSystem : public barrett::systems::System {
 public:
  Input<jp_type> angles;
  Input<jv_type> rates;
  Output<jt_type> torques;

  TickSystem(BarrettArm::Controller& controller, double period_s)
      : barrett::systems::System("handover controller"),
        angles(this),
        rates(this),
        torques(this, &torques_value_),
        controller_(controller),
        period_s_(period_s) {}
  ~TickSystem() override { mandatoryCleanUp(); }

 protected:
  void operate() override {
    const double now_s = barrett::highResolutionSystemTime();
    if (!started_) first_s_ = now_s;
    started_ = true;
    BarrettArm::Joints tau{};
    controller_.tick(std::lround((now_s - first_s_) / period_s_), to_joints(angles.getValue()),
                     to_joints(rates.getValue()), tau);
    for (int j = 0; j < 4; ++j) command_[j] = tau[j];
    torques_value_->setData(&command_);
  }

 private:
  // Set by the torques output's constructor above: a default initialiser here would run after
  // it and erase the handle.
  Output<jt_type>::Value* torques_value_;
  BarrettArm::Controller& controller_;
  const double period_s_;
  jt_type command_;
  bool started_ = false;
  double first_s_ = 0.0;  // the clock at the first tick
};

}  // namespace

struct BarrettArm::Parts {
  Parts(const std::string& config, double period_s)
      : products(config.empty() ? nullptr : config.c_str()), period_s(period_s) {}
  barrett::ProductManager products;
  const double period_s;
  barrett::systems::Wam<4>* wam = nullptr;  // owned by products
  barrett::Hand* hand = nullptr;            // owned by products
  std::unique_ptr<TickSystem> system;
};

BarrettArm::BarrettArm(const std::string& product_manager_config, double control_period_s,
                       bool hand)
    : parts_(new Parts(product_manager_config, control_period_s)) {
  barrett::ProductManager& products = parts_->products;
  products.waitForWam();
  products.wakeAllPucks();
  if (!products.foundWam4())
    throw std::runtime_error("no 4-DOF WAM on the bus (libbarrett config '" +
                             product_manager_config + "')");
  products.getExecutionManager(control_period_s);  // before the WAM: it sets the period
  parts_->wam = products.getWam4(true);            // waits for Shift-activate
  if (hand) {
    if (!products.foundHand())
      throw std::runtime_error("no BarrettHand on the bus; set 'hand: false' to run without");
    parts_->hand = products.getHand();
    parts_->hand->initialize();
  }
}

BarrettArm::~BarrettArm() = default;

void BarrettArm::move_to(const Joints& angles, double velocity_rad_per_s,
                         double acceleration_rad_per_s2) {
  jp_type target;
  for (int j = 0; j < 4; ++j) target[j] = angles[j];
  parts_->wam->gravityCompensate(true);
  parts_->wam->moveTo(target, true, velocity_rad_per_s, acceleration_rad_per_s2);
}

void BarrettArm::start(Controller& controller) {
  barrett::systems::Wam<4>& wam = *parts_->wam;
  parts_->system.reset(new TickSystem(controller, parts_->period_s));
  barrett::systems::connect(wam.jpOutput, parts_->system->angles);
  barrett::systems::connect(wam.jvOutput, parts_->system->rates);
  wam.gravityCompensate(false);
  wam.trackReferenceSignal(parts_->system->torques);
}

void BarrettArm::hold() {
  barrett::systems::Wam<4>& wam = *parts_->wam;
  wam.gravityCompensate(false);
  wam.moveTo(wam.getJointPositions(), false);  // libbarrett's joint hold replaces the controller
  parts_->system.reset();                      // its clean-up disconnects it
}

bool BarrettArm::active() const {
  barrett::SafetyModule* safety = parts_->products.getSafetyModule();
  return safety && safety->getMode() == barrett::SafetyModule::ACTIVE;
}

bool BarrettArm::has_hand() const { return parts_->hand != nullptr; }

void BarrettArm::close_hand() { parts_->hand->close(barrett::Hand::GRASP, false); }

void BarrettArm::open_hand() { parts_->hand->open(barrett::Hand::GRASP, false); }

}  // namespace handover
