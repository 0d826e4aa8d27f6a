#include "plants/endpoint/endpoint_plant.hpp"

#include <cmath>
#include <limits>

#include "core/random.hpp"
#include "plants/true_state.hpp"

namespace handover {
namespace {

bool holds_object(GraspMode mode) { return mode != GraspMode::empty; }

// ẍ = F / M per axis, with F and M as in eqs. 4-6 for the current mode.
class EndpointOde final : public OdeSystem {
 public:
  EndpointOde(const EndpointPlantConfig& config, double object_mass_kg, Eigen::Vector3d bias_N)
      : config_(config), object_mass_kg_(object_mass_kg), bias_N_(std::move(bias_N)) {}

  void derivative(double t, const double* y, double* dy) const override {
    const ImpedanceParameters& p = config_.impedance;
    const Eigen::Vector3d xd1 = plan->wam1.sample(t).position_m;
    const Eigen::Vector3d xd2 = plan->wam2.sample(t).position_m;
    const double mass = total_mass();
    for (int i = 0; i < 3; ++i) {
      const double x = y[i], v = y[3 + i];
      double force = p.wam2_stiffness_N_per_m[i] * (xd2[i] - x) - p.wam2_damping_N_s_per_m[i] * v +
                     bias_N_[i] - friction(v);
      if (mode == GraspMode::both)
        force += p.wam1_stiffness_N_per_m[i] * (xd1[i] - x) - p.wam1_damping_N_s_per_m[i] * v;
      if (i == 2 && holds_object(mode)) force -= object_mass_kg_ * p.gravity_m_per_s2;
      dy[i] = v;
      dy[3 + i] = force / mass;
    }
  }

  bool jacobian(double, const double* y, double* matrix) const override {
    const ImpedanceParameters& p = config_.impedance;
    Eigen::Map<Eigen::Matrix<double, 6, 6>> J(matrix);
    J.setZero();
    const double mass = total_mass();
    for (int i = 0; i < 3; ++i) {
      double stiffness = p.wam2_stiffness_N_per_m[i];
      double damping = p.wam2_damping_N_s_per_m[i] + friction_slope(y[3 + i]);
      if (mode == GraspMode::both) {
        stiffness += p.wam1_stiffness_N_per_m[i];
        damping += p.wam1_damping_N_s_per_m[i];
      }
      J(i, 3 + i) = 1.0;
      J(3 + i, i) = -stiffness / mass;
      J(3 + i, 3 + i) = -damping / mass;
    }
    return true;
  }

  const Plan* plan = nullptr;
  GraspMode mode = GraspMode::empty;

 private:
  double total_mass() const {
    const ImpedanceParameters& p = config_.impedance;
    return p.wam2_mass_kg + (holds_object(mode) ? object_mass_kg_ : 0.0) +
           (mode == GraspMode::both ? p.wam1_mass_kg : 0.0);
  }
  // Smooth Coulomb friction: a tanh keeps the right-hand side differentiable for CVODE.
  double friction(double v) const {
    const UnmodelledEffects& e = config_.effects;
    return e.coulomb_friction_N * std::tanh(v / e.coulomb_smoothing_velocity_m_per_s);
  }
  double friction_slope(double v) const {
    const UnmodelledEffects& e = config_.effects;
    const double c = std::cosh(v / e.coulomb_smoothing_velocity_m_per_s);
    return e.coulomb_friction_N / (e.coulomb_smoothing_velocity_m_per_s * c * c);
  }

  const EndpointPlantConfig& config_;
  double object_mass_kg_;
  Eigen::Vector3d bias_N_;
};

struct PendingOutcome {
  HandCommand command;
  double time_s;
};

struct EndpointState final : PlantState {
  EndpointState(const EndpointPlantConfig& config, const TrialConditions& conditions,
                const Eigen::Vector3d& bias_N)
      : ode(config, conditions.object_mass_kg, bias_N),
        integrator(ode, 6, config.integrator),
        noise(conditions.seed, conditions.trial, RandomPurpose::sensor_noise),
        timing(conditions.seed, conditions.trial, RandomPurpose::command_timing) {}

  EndpointOde ode;  // declared before the integrator, which keeps a reference to it
  CvodeIntegrator integrator;
  RandomStream noise;
  RandomStream timing;
  Eigen::Vector3d encoder_offset_m = Eigen::Vector3d::Zero();
  size_t windows_scheduled = 0;
  std::optional<PendingOutcome> pending;
};

}  // namespace

EndpointPlantConfig EndpointPlantConfig::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

const ConfigSchema<EndpointPlantConfig>& endpoint_plant_config_schema() {
  using E = UnmodelledEffects;
  static const ConfigSchema<E> effects{
      field("gravity_compensation_bias_sigma_N", &E::gravity_compensation_bias_sigma_N,
            kNonNegative),
      field("coulomb_friction_N", &E::coulomb_friction_N, kNonNegative),
      field("coulomb_smoothing_velocity_m_per_s", &E::coulomb_smoothing_velocity_m_per_s,
            kPositive),
      field("encoder_offset_sigma_m", &E::encoder_offset_sigma_m, kNonNegative),
  };
  using C = EndpointPlantConfig;
  static const ConfigSchema<C> schema{
      section("impedance", &C::impedance, impedance_parameters_schema()),
      section("unmodelled_effects", &C::effects, effects),
      section("encoder_noise", &C::noise, encoder_noise_schema()),
      section("integrator", &C::integrator, integrator_options_schema()),
      field("sample_period_s", &C::sample_period_s, {1e-4, 10.0}),
  };
  return schema;
}

EndpointPlantConfig EndpointPlantConfig::read(const ConfigMap& root) {
  return endpoint_plant_config_schema().read(root);
}

EndpointPlant::EndpointPlant(EndpointPlantConfig config) : config_(std::move(config)) {}

std::vector<std::string> EndpointPlant::extra_columns() const { return true_state_columns(); }

Eigen::Vector3d EndpointPlant::equilibrium(GraspMode mode, const Eigen::Vector3d& setpoint1_m,
                                           const Eigen::Vector3d& setpoint2_m,
                                           double object_mass_kg,
                                           const Eigen::Vector3d& bias_force_N) const {
  const ImpedanceParameters& p = config_.impedance;
  Eigen::Vector3d stiffness = p.wam2_stiffness_N_per_m;
  Eigen::Vector3d force = p.wam2_stiffness_N_per_m.cwiseProduct(setpoint2_m) + bias_force_N;
  if (mode == GraspMode::both) {
    stiffness += p.wam1_stiffness_N_per_m;
    force += p.wam1_stiffness_N_per_m.cwiseProduct(setpoint1_m);
  }
  if (holds_object(mode)) force.z() -= object_mass_kg * p.gravity_m_per_s2;
  return force.cwiseQuotient(stiffness);
}

std::unique_ptr<PlantState> EndpointPlant::do_start(const Task& task,
                                                    const TrialConditions& conditions) const {
  RandomStream parameters(conditions.seed, conditions.trial, RandomPurpose::plant_parameters);
  Eigen::Vector3d bias_N, offset_m;
  for (int i = 0; i < 3; ++i)
    bias_N[i] = parameters.normal(0.0, config_.effects.gravity_compensation_bias_sigma_N);
  for (int i = 0; i < 3; ++i)
    offset_m[i] = parameters.normal(0.0, config_.effects.encoder_offset_sigma_m);
  auto state = std::make_unique<EndpointState>(config_, conditions, bias_N);
  state->encoder_offset_m = offset_m;
  state->ode.plan = &task.plan;
  state->ode.mode = task.scenario.initial_mode;
  // Start at rest where the arm would settle, so the run opens without a transient.
  Eigen::VectorXd initial(6);
  initial << equilibrium(task.scenario.initial_mode, task.plan.wam1.sample(0.0).position_m,
                         task.plan.wam2.sample(0.0).position_m, conditions.object_mass_kg, bias_N),
      Eigen::Vector3d::Zero();
  state->integrator.reset(0.0, initial);
  return state;
}

void EndpointPlant::do_advance(PlantState& plant_state, const Plan& plan, double time_s) const {
  auto& s = static_cast<EndpointState&>(plant_state);
  s.ode.plan = &plan;
  while (s.integrator.time_s() < time_s) {
    const double now = s.integrator.time_s();
    // A command's window opening: its physical outcome falls at an unknown instant inside it.
    while (s.windows_scheduled < plan.commands.size() &&
           plan.commands[s.windows_scheduled].start_s <= now) {
      const CommandWindow& window = plan.commands[s.windows_scheduled++];
      const double instant =
          std::max(now, window.start_s + s.timing.uniform(0.0, window.duration_s));
      s.pending = PendingOutcome{window.command, instant};
    }
    double stop = std::min(time_s, plan.next_breakpoint_after(now));
    const bool switches = s.pending && s.pending->time_s <= stop;
    if (switches) stop = std::max(s.pending->time_s, std::nextafter(now, time_s));
    s.integrator.advance_to(stop);
    if (switches) {
      s.ode.mode = s.scenario.outcomes.after(s.pending->command, s.ode.mode);
      s.pending.reset();
    }
    // No step may straddle a discontinuity in the right-hand side: start afresh after each.
    if (switches || stop < time_s) s.integrator.reset(stop, s.integrator.state());
  }
}

PlantSample EndpointPlant::do_sample(PlantState& plant_state, const Plan& plan) const {
  auto& s = static_cast<EndpointState&>(plant_state);
  const double t = s.integrator.time_s();
  const auto state = s.integrator.state();
  PlantSample out;
  TraceSample& sample = out.sample;
  sample.time_s = s.time_s;
  for (int i = 0; i < 3; ++i) {
    sample.position_m[i] =
        state[i] + s.encoder_offset_m[i] + s.noise.normal(0.0, config_.noise.position_sigma_m);
    sample.velocity_m_per_s[i] =
        state[3 + i] + s.noise.normal(0.0, config_.noise.velocity_sigma_m_per_s);
  }
  sample.setpoint1_m = plan.wam1.sample(t).position_m;
  sample.setpoint2_m = plan.wam2.sample(t).position_m;
  sample.command = plan.command_at(s.time_s);
  sample.mode = s.ode.mode;
  append_true_state(state.head<3>(), state.segment<3>(3), out.extras);
  return out;
}

}  // namespace handover
