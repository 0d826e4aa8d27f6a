#pragma once
// What the real WAM driver needs, read from configs/wam_driver.yaml: libbarrett's own
// configuration, WAM2's arm file (the controller's model: kinematics, masses for gravity
// compensation, torque limits), the impedance controller the simulated arm runs, and timing.
// Parsed without libbarrett, so a bad file is caught and tested everywhere.
#include <string>

#include "robot/impedance_controller.hpp"
#include "robot/wam4_model.hpp"

namespace handover {

struct WamDriverConfig {
  // libbarrett's ProductManager configuration (bus, WAM), named relative to the driver's file
  // unless absolute; empty: libbarrett's default (/etc/barrett/default.conf). Built against
  // the simulated WAM, a simulated WAM file (configs/simulated_wam.yaml).
  std::string product_manager_config;
  Wam4Parameters wam2;
  ImpedanceControllerConfig controller;
  double control_period_s = 0.002;  // libbarrett's execution manager: 500 Hz
  double sample_period_s = 0.1;     // the trace, = the estimator's step
  // The move to the task's first set point before the trial (libbarrett's joint trajectory).
  double approach_velocity_rad_per_s = 0.5;
  double approach_acceleration_rad_per_s2 = 0.5;
  bool hand = true;                // send WAM2-OPEN and WAM2-CLOSE to a BarrettHand
  double reading_timeout_s = 1.0;  // no new reading for this long: the loop has stopped

  // Readings the recorder must hold for a run of `duration_s`, with a second's margin.
  size_t recorder_capacity(double duration_s) const;

  static WamDriverConfig load(const std::string& path);
  static WamDriverConfig read(const ConfigMap& root);
};
const ConfigSchema<WamDriverConfig>& wam_driver_config_schema();

}  // namespace handover
