#include "plants/bullet/bullet_plant_config.hpp"

#include <cmath>

namespace handover {

const ConfigSchema<BulletPlantConfig>& bullet_plant_config_schema() {
  using P = PhysicsSettings;
  static const ConfigSchema<P> physics{
      field("time_step_s", &P::time_step_s, {1e-4, 0.002}),
      field("solver_iterations", &P::solver_iterations, {1, 1000}),
      field("solver_residual_threshold", &P::solver_residual_threshold, kNonNegative),
  };
  using S = HandSettings;
  static const ConfigSchema<S> pads{
      field("grasp_center_in_tool_m", &S::grasp_center_in_tool_m),
      field("pad_half_extents_m", &S::pad_half_extents_m, kPositive),
      field("pad_mass_kg", &S::pad_mass_kg, kPositive),
      field("open_gap_m", &S::open_gap_m, kPositive),
      field("torsional_friction_radius_m", &S::torsional_friction_radius_m, kNonNegative),
      field("centring_stiffness_N_per_m", &S::centring_stiffness_N_per_m, kNonNegative),
      field("centring_damping_N_s_per_m", &S::centring_damping_N_s_per_m, kNonNegative),
  };
  using H = BulletHandConfig;
  static const ConfigSchema<H> hands{
      flattened(&H::pads, pads),
      field("closing_time_s", &H::closing_time_s, kPositive),
  };
  using M = ContactModeConfig;
  static const ConfigSchema<M> contact_mode{
      field("normal_force_threshold_N", &M::normal_force_threshold_N, kPositive),
      field("debounce_s", &M::debounce_s, kNonNegative),
  };
  using R = BulletRandomisation;
  static const ConfigSchema<R> randomisation{
      field("encoder_offset_sigma_rad", &R::encoder_offset_sigma_rad, kNonNegative),
      interval("friction", &R::friction_low, &R::friction_high, kNonNegative),
      interval("grip_force_N", &R::grip_force_low_N, &R::grip_force_high_N, kPositive),
      interval("mass_scale", &R::mass_scale_low, &R::mass_scale_high, kPositive),
  };
  using F = BulletFailureCause;
  static const ConfigSchema<F> cause{
      field("wam2_encoder_offset_rad", &F::wam2_encoder_offset_rad, Presence::kOptional),
      field("wam1_stuck_closed", &F::wam1_stuck_closed, Presence::kOptional),
      field("wam2_grip_force_N", &F::wam2_grip_force_N, Presence::kOptional, kNonNegative),
  };
  using C = BulletPlantConfig;
  static const ConfigSchema<C> object{
      field("half_extents_m", &C::object, &ObjectSettings::half_extents_m, kPositive),
      field("support_friction", &C::support_friction, kNonNegative),
  };
  static const ConfigSchema<C> schema{
      {
          file_field("arm_plant_file", &C::arms, TwoArmPlantConfig::load),
          section("physics", &C::physics, physics),
          section("hands", &C::hand, hands),
          group("object", object),
          section("contact_mode", &C::contact_mode, contact_mode),
          section("randomisation", &C::randomisation, randomisation),
          named_entries("scenarios", &C::scenarios, cause, Presence::kOptional),
      },
      [](const ConfigMap& root, const C& config) {
        const double ticks = config.arms.control_period_s / config.physics.time_step_s;
        if (std::abs(ticks - std::round(ticks)) > 1e-9)
          throw root.error("physics", "time_step_s must divide the arm plant's control_period_s");
        if (2.0 * config.object.half_extents_m.y() >= config.hand.pads.open_gap_m)
          throw root.map("hands").error("open_gap_m",
                                        "must be wider than the object (2 × half_extents_m[1])");
      }};
  return schema;
}

BulletPlantConfig BulletPlantConfig::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

BulletPlantConfig BulletPlantConfig::read(const ConfigMap& root) {
  BulletPlantConfig config = bullet_plant_config_schema().read(root);
  config.physics.gravity_m_per_s2 = config.arms.wam1.gravity_m_per_s2;
  return config;
}

}  // namespace handover
