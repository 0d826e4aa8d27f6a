#include "plants/bullet/bullet_plant_config.hpp"

#include <filesystem>

namespace handover {
namespace {

// [low, high] with low <= high, in `range`.
std::pair<double, double> interval(const ConfigMap& map, const std::string& key, Range range) {
  const std::vector<double> values = map.numbers(key, 2, range);
  if (values[0] > values[1]) throw map.error(key, "must be [low, high] with low <= high");
  return {values[0], values[1]};
}

BulletFailureCause read_cause(const ConfigMap& map) {
  BulletFailureCause cause;
  if (map.has("wam2_encoder_offset_rad")) {
    const std::vector<double> offset = map.numbers("wam2_encoder_offset_rad", kArmJointCount);
    for (int j = 0; j < kArmJointCount; ++j) cause.wam2_encoder_offset_rad(j) = offset[j];
  }
  cause.wam1_stuck_closed = map.boolean_or("wam1_stuck_closed", false);
  cause.wam2_grip_force_N = map.number_or("wam2_grip_force_N", 0.0, kNonNegative);
  map.reject_unknown_keys();
  return cause;
}

}  // namespace

BulletPlantConfig BulletPlantConfig::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

BulletPlantConfig BulletPlantConfig::read(const ConfigMap& root) {
  BulletPlantConfig config;
  std::filesystem::path arm_file = root.text("arm_plant_file");
  if (arm_file.is_relative())
    arm_file = std::filesystem::path(root.file()).parent_path() / arm_file;
  config.arms = TwoArmPlantConfig::load(arm_file.string());

  const ConfigMap physics = root.map("physics");
  config.physics.time_step_s = physics.number("time_step_s", {1e-4, 0.002});
  config.physics.solver_iterations = physics.integer("solver_iterations", {1, 1000});
  config.physics.solver_residual_threshold =
      physics.number("solver_residual_threshold", kNonNegative);
  physics.reject_unknown_keys();
  config.physics.gravity_m_per_s2 = config.arms.wam1.gravity_m_per_s2;
  const double ticks = config.arms.control_period_s / config.physics.time_step_s;
  if (std::abs(ticks - std::round(ticks)) > 1e-9)
    throw root.error("physics", "time_step_s must divide the arm plant's control_period_s");

  const ConfigMap hand = root.map("hands");
  HandSettings& pads = config.hand.pads;
  pads.grasp_center_in_tool_m = hand.vector3("grasp_center_in_tool_m");
  pads.pad_half_extents_m = hand.vector3("pad_half_extents_m", kPositive);
  pads.pad_mass_kg = hand.number("pad_mass_kg", kPositive);
  pads.open_gap_m = hand.number("open_gap_m", kPositive);
  pads.torsional_friction_radius_m = hand.number("torsional_friction_radius_m", kNonNegative);
  config.hand.closing_time_s = hand.number("closing_time_s", kPositive);
  pads.centring_stiffness_N_per_m = hand.number("centring_stiffness_N_per_m", kNonNegative);
  pads.centring_damping_N_s_per_m = hand.number("centring_damping_N_s_per_m", kNonNegative);
  hand.reject_unknown_keys();

  const ConfigMap object = root.map("object");
  config.object.half_extents_m = object.vector3("half_extents_m", kPositive);
  config.support_friction = object.number("support_friction", kNonNegative);
  object.reject_unknown_keys();
  if (2.0 * config.object.half_extents_m.y() >= pads.open_gap_m)
    throw hand.error("open_gap_m", "must be wider than the object (2 × half_extents_m[1])");

  const ConfigMap mode = root.map("contact_mode");
  config.contact_mode.normal_force_threshold_N = mode.number("normal_force_threshold_N", kPositive);
  config.contact_mode.debounce_s = mode.number("debounce_s", kNonNegative);
  mode.reject_unknown_keys();

  const ConfigMap random = root.map("randomisation");
  BulletRandomisation& r = config.randomisation;
  r.encoder_offset_sigma_rad = random.number("encoder_offset_sigma_rad", kNonNegative);
  std::tie(r.friction_low, r.friction_high) = interval(random, "friction", kNonNegative);
  std::tie(r.grip_force_low_N, r.grip_force_high_N) = interval(random, "grip_force_N", kPositive);
  std::tie(r.mass_scale_low, r.mass_scale_high) = interval(random, "mass_scale", kPositive);
  random.reject_unknown_keys();

  if (root.has("scenarios")) {
    const ConfigMap scenarios = root.map("scenarios");
    for (const std::string& name : scenarios.keys())
      config.scenarios[name] = read_cause(scenarios.map(name));
  }
  root.reject_unknown_keys();
  return config;
}

}  // namespace handover
