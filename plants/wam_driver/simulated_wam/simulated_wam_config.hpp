#pragma once
// The simulated WAM behind the simulated libbarrett (configs/simulated_wam.yaml, given to the
// driver as its ProductManager file): the world it runs (the two-arm plant on a task, WAM1
// following the task by itself as a second program would), its clock, libbarrett's joint hold,
// and the faults it can inject at the hardware boundary.
#include <limits>
#include <optional>
#include <string>

#include "core/config_schema.hpp"
#include "plants/arm/two_arm_plant_config.hpp"

namespace handover {

struct SimulatedWamFaults {
  // The execution manager skips `dropped_ticks` periods from `drop_from_s`: no reading reaches
  // the controller and the pucks keep the last torques.
  double drop_from_s = std::numeric_limits<double>::infinity();
  long dropped_ticks = 0;
  // At `stall_at_s` the loop stops for `stall_wall_s` of wall-clock time (a blocked thread).
  double stall_at_s = std::numeric_limits<double>::infinity();
  double stall_wall_s = 0.0;
  // The pucks clip each joint's torque to this (silently, as motor pucks do).
  std::optional<JointVector> puck_torque_limit_N_m;
  // A commanded torque beyond this is a torque fault: the safety module goes idle, torques off.
  std::optional<JointVector> safety_torque_limit_N_m;
  // The safety module E-stops here: torques off.
  std::optional<double> estop_at_s;
};

struct SimulatedWamConfig {
  TwoArmPlantConfig world;  // WAM2 of it is the simulated WAM; WAM1 runs the task by itself
  std::string task_file;    // absolute (named relative to the simulated WAM file)
  std::string scenario = "transfer";
  double object_mass_kg = 2.05;
  uint64_t seed = 1;
  uint64_t trial = 0;
  // Simulated seconds per wall-clock second; the loop runs no faster than this.
  double real_time_factor = 20.0;
  // libbarrett's joint-position hold (moveTo, hold) as a PD on each joint, gravity compensated.
  JointVector hold_stiffness_N_m_per_rad = JointVector(900.0, 2500.0, 600.0, 500.0);
  JointVector hold_damping_N_m_s_per_rad = JointVector(10.0, 20.0, 5.0, 2.0);
  // Before a controller first takes over, the world has not started: moveTo may only name the
  // rest pose (the task's first WAM2 set point), within this.
  double rest_tolerance_rad = 0.02;
  SimulatedWamFaults faults;

  static SimulatedWamConfig load(const std::string& path);
  static SimulatedWamConfig read(const ConfigMap& root);
};
const ConfigSchema<SimulatedWamConfig>& simulated_wam_config_schema();

}  // namespace handover
