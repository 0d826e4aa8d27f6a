#include "plants/arm/two_arm_plant_config.hpp"

#include "core/text_file.hpp"

namespace handover {

const ConfigSchema<Wam4Parameters>& arm_entry_schema() {
  using W = Wam4Parameters;
  static const ConfigSchema<W> schema{
      custom<W>(describe_field("file", "arm file", Presence::kRequired),
                [](const ConfigMap& map, W& arm) {
                  arm = load_wam4_parameters(path_beside(map.file(), map.text("file")));
                }),
      custom<W>(base_pose_description(Presence::kOptional),  // overrides the arm file's
                [](const ConfigMap& map, W& arm) {
                  if (map.has("base")) arm.base_in_world = read_base_pose(map.map("base"));
                }),
  };
  return schema;
}

const ConfigSchema<TwoArmPlantConfig>& two_arm_plant_config_schema() {
  using G = GraspCompliance;
  static const ConfigSchema<G> grasp{
      field("stiffness_N_per_m", &G::stiffness_N_per_m, kPositive),
      field("damping_N_s_per_m", &G::damping_N_s_per_m, kPositive),
      field("closing_time_s", &G::closing_time_s, kPositive),
  };
  using E = ArmPlantEffects;
  static const ConfigSchema<E> effects{
      field("coulomb_smoothing_rad_per_s", &E::coulomb_smoothing_rad_per_s, kPositive),
      field("encoder_offset_sigma_rad", &E::encoder_offset_sigma_rad, kNonNegative),
  };
  using C = TwoArmPlantConfig;
  static const ConfigSchema<C> arms{
      section("wam1", &C::wam1, arm_entry_schema()),
      section("wam2", &C::wam2, arm_entry_schema()),
  };
  static const ConfigSchema<C> schema{
      {
          group("arms", arms),
          file_field("controller_file", &C::controller, load_impedance_controller_config),
          field("control_period_s", &C::control_period_s, {1e-5, 0.1}),
          section("grasp", &C::grasp, grasp),
          section("effects", &C::effects, effects),
          section("encoder_noise", &C::noise, encoder_noise_schema()),
          section("integrator", &C::integrator, integrator_options_schema()),
          field("reset_at_control_ticks", &C::reset_at_control_ticks, Presence::kOptional),
          field("sample_period_s", &C::sample_period_s, {1e-4, 10.0}),
      },
      [](const ConfigMap& map, const C& config) {
        if (config.sample_period_s < config.control_period_s)
          throw map.error("sample_period_s", "must not be shorter than control_period_s");
      }};
  return schema;
}

TwoArmPlantConfig TwoArmPlantConfig::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

TwoArmPlantConfig TwoArmPlantConfig::read(const ConfigMap& root) {
  return two_arm_plant_config_schema().read(root);
}

}  // namespace handover
