#pragma once
// The simulated WAM's libbarrett: the ProductManager, whose "bus" is a simulated WAM
// (handover::SimulatedWam) described by the configuration file it is given.
#include <cstddef>
#include <memory>

#include "barrett/products/hand.h"
#include "barrett/products/safety_module.h"

namespace barrett {
namespace systems {
template <size_t DOF>
class Wam;
class RealTimeExecutionManager;
}  // namespace systems

class ProductManager {
 public:
  // `configFile`: a simulated WAM file (configs/simulated_wam.yaml); NULL is an error, since
  // there is no default bus to simulate.
  explicit ProductManager(const char* configFile = NULL);
  ~ProductManager();
  ProductManager(const ProductManager&) = delete;
  ProductManager& operator=(const ProductManager&) = delete;

  void waitForWam(bool promptOnZeroing = true);
  void wakeAllPucks() const {}
  bool foundWam4() const;
  bool foundHand() const;
  // The period is the simulated execution manager's; the priority is not simulated.
  systems::RealTimeExecutionManager* getExecutionManager(double period_s = 0.002,
                                                         int rt_priority = 50);
  void startExecutionManager();
  // Shift-activate is simulated as pressed at once; configPath is not used.
  systems::Wam<4>* getWam4(bool waitForShiftActivate = true, const char* configPath = NULL);
  Hand* getHand();
  SafetyModule* getSafetyModule();

 private:
  std::unique_ptr<handover::SimulatedWam> wam_;
  std::unique_ptr<systems::RealTimeExecutionManager> execution_manager_;
  std::unique_ptr<systems::Wam<4>> wam4_;
  std::unique_ptr<Hand> hand_;
  std::unique_ptr<SafetyModule> safety_module_;
};

}  // namespace barrett
