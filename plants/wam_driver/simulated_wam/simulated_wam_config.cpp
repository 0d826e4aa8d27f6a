#include "plants/wam_driver/simulated_wam/simulated_wam_config.hpp"

#include "core/text_file.hpp"

namespace handover {

const ConfigSchema<SimulatedWamConfig>& simulated_wam_config_schema() {
  using F = SimulatedWamFaults;
  static const ConfigSchema<F> faults{
      field("drop_from_s", &F::drop_from_s, Presence::kOptional, kNonNegative),
      field("dropped_ticks", &F::dropped_ticks, Presence::kOptional, {0, 1e6}),
      field("stall_at_s", &F::stall_at_s, Presence::kOptional, kNonNegative),
      field("stall_wall_s", &F::stall_wall_s, Presence::kOptional, {0.0, 60.0}),
      field("puck_torque_limit_N_m", &F::puck_torque_limit_N_m, Presence::kOptional, kNonNegative),
      field("safety_torque_limit_N_m", &F::safety_torque_limit_N_m, Presence::kOptional,
            kNonNegative),
      field("estop_at_s", &F::estop_at_s, Presence::kOptional, kNonNegative),
  };
  using C = SimulatedWamConfig;
  static const ConfigSchema<C> schema{
      file_field("plant_file", &C::world, TwoArmPlantConfig::load),
      custom<C>(describe_field("task_file", "task file", Presence::kRequired),
                [](const ConfigMap& map, C& config) {
                  config.task_file = path_beside(map.file(), map.text("task_file"));
                }),
      field("scenario", &C::scenario, Presence::kOptional),
      field("object_mass_kg", &C::object_mass_kg, Presence::kOptional, kNonNegative),
      field("seed", &C::seed, Presence::kOptional),
      field("trial", &C::trial, Presence::kOptional),
      field("real_time_factor", &C::real_time_factor, Presence::kOptional, {0.01, 1e4}),
      field("hold_stiffness_N_m_per_rad", &C::hold_stiffness_N_m_per_rad, Presence::kOptional,
            kNonNegative),
      field("hold_damping_N_m_s_per_rad", &C::hold_damping_N_m_s_per_rad, Presence::kOptional,
            kNonNegative),
      field("rest_tolerance_rad", &C::rest_tolerance_rad, Presence::kOptional, kPositive),
      section("faults", &C::faults, faults, Presence::kOptional),
  };
  return schema;
}

SimulatedWamConfig SimulatedWamConfig::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

SimulatedWamConfig SimulatedWamConfig::read(const ConfigMap& root) {
  return simulated_wam_config_schema().read(root);
}

}  // namespace handover
