#pragma once
// Everything the two-arm plant needs, read once from configs/plant_arm.yaml: both WAM4 arms
// (their own files, with an optional base pose that overrides the file's), the impedance
// controller both arms run, the grasp's compliance, the plant's unmodelled effects, the
// encoders' noise and the integrator.
#include <string>

#include "plants/cvode_integrator.hpp"
#include "plants/encoder_noise.hpp"
#include "robot/impedance_controller.hpp"
#include "robot/wam4_model.hpp"

namespace handover {

// An arm entry {file: arm.yaml, base: {position_m, yaw_deg}}: the arm file (relative to the
// config) with an optional base pose that overrides the file's.
const ConfigSchema<Wam4Parameters>& arm_entry_schema();

// A closed hand holds the object's point mass at its tool point by a spring-damper (rest
// length zero): stiff enough that the object sits in the palm, soft enough that CVODE's steps
// are not set by it.
struct GraspCompliance {
  double stiffness_N_per_m = 5000.0;
  double damping_N_s_per_m = 100.0;
  // A hand takes this long to close (docs/model.md: about 0.5 s): its spring and damper build up
  // smoothly from the outcome instant, instead of snapping the object into the palm.
  double closing_time_s = 0.5;
};

struct ArmPlantEffects {
  // Joint Coulomb friction (the arm files' coulomb_friction_N_m) is F_c tanh(q̇ / this).
  double coulomb_smoothing_rad_per_s = 0.01;
  double encoder_offset_sigma_rad = 0.003;  // per joint, drawn once per trial
};

struct TwoArmPlantConfig {
  Wam4Parameters wam1;
  Wam4Parameters wam2;
  ImpedanceControllerConfig controller;
  double control_period_s = 0.002;  // 500 Hz, torques held between ticks
  GraspCompliance grasp;
  ArmPlantEffects effects;
  EncoderNoise noise;  // added at WAM2's endpoint, after forward kinematics
  IntegratorOptions integrator;
  // true: CVODE restarts at every control tick (each torque change is a discontinuity);
  // false: it only stops there, keeping its step history (see two_arm_plant.cpp).
  bool reset_at_control_ticks = false;
  double sample_period_s = 0.1;

  // Arm and controller files are named relative to the plant file's folder.
  static TwoArmPlantConfig load(const std::string& path);
  static TwoArmPlantConfig read(const ConfigMap& root);
};
const ConfigSchema<TwoArmPlantConfig>& two_arm_plant_config_schema();

}  // namespace handover
