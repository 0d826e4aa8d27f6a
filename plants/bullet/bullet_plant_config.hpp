#pragma once
// Everything the Bullet plant needs, read once from configs/plant_bullet.yaml: the arm plant's
// file (both WAM4 arms, the impedance controller at its control period, WAM2's encoder noise,
// the sample period), the physics step, the hands, the object, how the true grasp mode is read
// from the contacts, the per-trial randomisation, and the physical cause each failure
// scenario of the task file is given.
#include <map>
#include <string>

#include "plants/arm/two_arm_plant_config.hpp"
#include "plants/bullet/bullet_scene.hpp"

namespace handover {

struct BulletHandConfig {
  HandSettings pads;            // geometry; each trial draws its grip force and friction
  double closing_time_s = 0.5;  // the pads' target travels from open to shut in this time
};

// A hand carries the object when its pads press on it with more than the threshold; a change
// of the carrying hands becomes the mode only once it has held for the debounce time.
struct ContactModeConfig {
  double normal_force_threshold_N = 2.0;
  double debounce_s = 0.1;
};

// Drawn once per trial from the trial's plant-parameter stream.
struct BulletRandomisation {
  double encoder_offset_sigma_rad = 0.01;  // both arms, each joint: the initialisation error
  double friction_low = 0.6, friction_high = 1.0;            // pad-object μ, uniform, per hand
  double grip_force_low_N = 30.0, grip_force_high_N = 50.0;  // per hand, uniform
  double mass_scale_low = 0.95, mass_scale_high = 1.05;      // × the trial's object mass, uniform
};

// What makes a scenario's failure happen (applied on top of the randomisation).
struct BulletFailureCause {
  JointVector wam2_encoder_offset_rad = JointVector::Zero();  // added to WAM2's initialisation
  bool wam1_stuck_closed = false;  // WAM1's finger actuator does not open on WAM1-OPEN
  double wam2_grip_force_N = 0.0;  // > 0: WAM2's pads push with only this much
};

struct BulletPlantConfig {
  TwoArmPlantConfig arms;  // its grasp springs and integrator are not used here
  PhysicsSettings physics;
  BulletHandConfig hand;
  ObjectSettings object;          // its mass is the trial's
  double support_friction = 0.5;  // object on the table and the floor
  ContactModeConfig contact_mode;
  BulletRandomisation randomisation;
  std::map<std::string, BulletFailureCause> scenarios;  // by the task file's scenario names

  static BulletPlantConfig load(const std::string& path);
  static BulletPlantConfig read(const ConfigMap& root);
};
const ConfigSchema<BulletPlantConfig>& bullet_plant_config_schema();

}  // namespace handover
