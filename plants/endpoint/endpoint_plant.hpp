#pragma once
// WAM2's endpoint under eqs. 4-6 of the paper (with x_d1 in eq. 6, docs/model.md erratum),
// integrated with CVODE, carrying the unmodelled effects the estimator's model does not know.
#include <string>

#include "core/impedance_parameters.hpp"
#include "plants/cvode_integrator.hpp"
#include "plants/encoder_noise.hpp"
#include "plants/plant.hpp"

namespace handover {

struct UnmodelledEffects {
  double gravity_compensation_bias_sigma_N = 2.0;  // per axis, drawn once per trial
  double coulomb_friction_N = 1.0;                 // per axis, F = −F_c tanh(v / v_s)
  double coulomb_smoothing_velocity_m_per_s = 0.005;
  double encoder_offset_sigma_m = 0.003;  // per axis, drawn once per trial
};

struct EndpointPlantConfig {
  ImpedanceParameters impedance;
  UnmodelledEffects effects;
  EncoderNoise noise;
  IntegratorOptions integrator;
  double sample_period_s = 0.1;

  static EndpointPlantConfig load(const std::string& path);
  static EndpointPlantConfig read(const ConfigMap& root);
};
const ConfigSchema<EndpointPlantConfig>& endpoint_plant_config_schema();

class EndpointPlant final : public Plant {
 public:
  explicit EndpointPlant(EndpointPlantConfig config);
  std::string name() const override { return "endpoint"; }
  // WAM2's true endpoint state (plants/true_state.hpp).
  std::vector<std::string> extra_columns() const override;
  const EndpointPlantConfig& config() const { return config_; }

  // Rest position of WAM2's endpoint in `mode` under constant set points, no friction: where the
  // forces of eqs. 4-6 (plus a constant bias force) balance.
  Eigen::Vector3d equilibrium(GraspMode mode, const Eigen::Vector3d& setpoint1_m,
                              const Eigen::Vector3d& setpoint2_m, double object_mass_kg,
                              const Eigen::Vector3d& bias_force_N) const;

 private:
  std::unique_ptr<PlantState> do_start(const Task& task,
                                       const TrialConditions& conditions) const override;
  void do_advance(PlantState& state, const Plan& plan, double time_s) const override;
  PlantSample do_sample(PlantState& state, const Plan& plan) const override;

  EndpointPlantConfig config_;
};

}  // namespace handover
