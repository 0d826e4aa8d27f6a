#include "plants/arm/two_arm_plant_config.hpp"

#include "core/text_file.hpp"

namespace handover {

std::string file_beside(const ConfigMap& config, const std::string& key) {
  return path_beside(config.file(), config.text(key));
}

Wam4Parameters read_arm_entry(const ConfigMap& arm) {
  Wam4Parameters parameters = load_wam4_parameters(file_beside(arm, "file"));
  if (arm.has("base")) parameters.base_in_world = read_base_pose(arm.map("base"));
  arm.reject_unknown_keys();
  return parameters;
}

TwoArmPlantConfig TwoArmPlantConfig::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

TwoArmPlantConfig TwoArmPlantConfig::read(const ConfigMap& root) {
  TwoArmPlantConfig config;
  const ConfigMap arms = root.map("arms");
  config.wam1 = read_arm_entry(arms.map("wam1"));
  config.wam2 = read_arm_entry(arms.map("wam2"));
  arms.reject_unknown_keys();
  config.controller = load_impedance_controller_config(file_beside(root, "controller_file"));
  config.control_period_s = root.number("control_period_s", {1e-5, 0.1});
  const ConfigMap grasp = root.map("grasp");
  config.grasp.stiffness_N_per_m = grasp.number("stiffness_N_per_m", kPositive);
  config.grasp.damping_N_s_per_m = grasp.number("damping_N_s_per_m", kPositive);
  config.grasp.closing_time_s = grasp.number("closing_time_s", kPositive);
  grasp.reject_unknown_keys();
  const ConfigMap effects = root.map("effects");
  config.effects.coulomb_smoothing_rad_per_s =
      effects.number("coulomb_smoothing_rad_per_s", kPositive);
  config.effects.encoder_offset_sigma_rad =
      effects.number("encoder_offset_sigma_rad", kNonNegative);
  effects.reject_unknown_keys();
  const ConfigMap noise = root.map("encoder_noise");
  config.noise.position_sigma_m = noise.number("position_sigma_m", kNonNegative);
  config.noise.velocity_sigma_m_per_s = noise.number("velocity_sigma_m_per_s", kNonNegative);
  noise.reject_unknown_keys();
  config.integrator = read_integrator_options(root.map("integrator"));
  config.reset_at_control_ticks = root.boolean_or("reset_at_control_ticks", false);
  config.sample_period_s = root.number("sample_period_s", {1e-4, 10.0});
  if (config.sample_period_s < config.control_period_s)
    throw root.error("sample_period_s", "must not be shorter than control_period_s");
  root.reject_unknown_keys();
  return config;
}

}  // namespace handover
