#include "pha/model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/impedance_parameters.hpp"
#include "pha/impedance_dynamics.hpp"

namespace handover {
namespace {

constexpr double kRowSumTolerance = 1e-9;

std::vector<std::string> read_names(const ConfigMap& map, const std::string& key) {
  std::vector<std::string> names;
  for (const std::string& name : map.text_list(key)) {
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw map.error(key, "name '" + name + "' appears twice");
    names.push_back(name);
  }
  if (names.empty()) throw map.error(key, "expected at least one name");
  return names;
}

int index_of(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

void check_symmetric(const ConfigMap& map, const std::string& key, const Eigen::MatrixXd& m,
                     bool definite) {
  if (!m.isApprox(m.transpose(), 1e-12) && (m - m.transpose()).norm() > 1e-15)
    throw map.error(key, "covariance must be symmetric");
  const double smallest =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff();
  if (definite ? !(smallest > 0.0) : smallest < -1e-12 * std::max(1.0, m.norm()))
    throw map.error(key, definite ? "covariance must be positive definite"
                                  : "covariance must be positive semi-definite");
}

// A stochastic matrix given as {from_mode: [p_to_0, p_to_1, ...]}; rows not given stay put.
Eigen::MatrixXd read_transition(const ConfigMap& map, const std::vector<std::string>& modes) {
  const int n = static_cast<int>(modes.size());
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Identity(n, n);
  for (const std::string& from : map.keys()) {
    const int row = index_of(modes, from);
    if (row < 0) throw map.error(from, "unknown mode '" + from + "'; known: " + joined(modes));
    std::vector<double> p = map.numbers(from, n, kProbability);
    double sum = 0.0;
    for (int to = 0; to < n; ++to) {
      matrix(row, to) = p[to];
      sum += p[to];
    }
    if (std::abs(sum - 1.0) > kRowSumTolerance)
      throw map.error(from,
                      "transition probabilities must sum to 1, they sum to " + std::to_string(sum));
  }
  return matrix;
}

// Eqs. 4-6 of the paper (x_d1 in eq. 6, docs/model.md erratum), per axis, state [x, ẋ] for x,y,z.
void build_impedance(PhaModel& model, const ConfigMap& dynamics,
                     std::optional<double> object_mass_kg) {
  if (model.modes != std::vector<std::string>{"empty", "WAM2", "both"})
    throw dynamics.error("type", "the impedance model's modes must be [empty, WAM2, both]");
  const ConfigMap impedance_map = dynamics.map("impedance");
  const ImpedanceParameters p = read_impedance_parameters(impedance_map);
  impedance_map.reject_unknown_keys();
  const double object_mass =
      object_mass_kg ? *object_mass_kg : dynamics.number("object_mass_kg", kNonNegative);
  if (object_mass_kg) dynamics.has("object_mass_kg");  // overridden, but still a known key
  const double acceleration_density =
      dynamics.number("process_acceleration_density_m2_per_s3", kNonNegative);
  const Eigen::Vector3d bias_force =
      dynamics.has("bias_force_N") ? dynamics.vector3("bias_force_N") : Eigen::Vector3d::Zero();
  const ConfigMap observation = dynamics.map("observation_noise");
  const double position_sigma = observation.number("position_sigma_m", kPositive);
  const double velocity_sigma = observation.number("velocity_sigma_m_per_s", kPositive);
  observation.reject_unknown_keys();
  const ConfigMap prior = dynamics.map("initial_state");
  const double prior_position_sigma = prior.number("position_sigma_m", kPositive);
  const double prior_velocity_sigma = prior.number("velocity_sigma_m_per_s", kPositive);
  prior.reject_unknown_keys();

  model.state_names = {"x", "y", "z", "vx", "vy", "vz"};
  model.input_columns = {"xd1_x", "xd1_y", "xd1_z", "xd2_x", "xd2_y", "xd2_z"};
  model.observation_columns = {"pos_x", "pos_y", "pos_z", "vel_x", "vel_y", "vel_z"};
  model.dynamics = impedance_mode_dynamics(p, object_mass, bias_force);
  model.C = Eigen::MatrixXd::Identity(6, 6);
  model.process_noise_density = Eigen::MatrixXd::Zero(6, 6);
  model.process_noise_density.diagonal().tail<3>().setConstant(acceleration_density);
  model.observation_noise = Eigen::MatrixXd::Zero(6, 6);
  model.observation_noise.diagonal() << Eigen::Vector3d::Constant(position_sigma * position_sigma),
      Eigen::Vector3d::Constant(velocity_sigma * velocity_sigma);
  model.initial_state_mean = Eigen::VectorXd::Zero(6);
  model.initial_state_covariance = Eigen::MatrixXd::Zero(6, 6);
  model.initial_state_covariance.diagonal()
      << Eigen::Vector3d::Constant(prior_position_sigma * prior_position_sigma),
      Eigen::Vector3d::Constant(prior_velocity_sigma * prior_velocity_sigma);
}

void build_linear(PhaModel& model, const ConfigMap& dynamics) {
  model.state_names = read_names(dynamics, "states");
  model.input_columns =
      dynamics.has("inputs") ? read_names(dynamics, "inputs") : std::vector<std::string>{};
  model.observation_columns = read_names(dynamics, "observations");
  const int n = model.state_size(), m = model.input_size(), p = model.observation_size();
  const ConfigMap modes = dynamics.map("modes");
  model.dynamics.clear();
  for (const std::string& name : model.modes) {
    if (!modes.has(name)) throw modes.error(name, "missing dynamics for mode '" + name + "'");
    const ConfigMap mode = modes.map(name);
    ModeDynamics d;
    d.A = mode.matrix("A", n, n);
    d.B = m > 0 ? mode.matrix("B", n, m) : Eigen::MatrixXd::Zero(n, 0);
    d.c = mode.has("c")
              ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(mode.numbers("c", n).data(), n))
              : Eigen::VectorXd::Zero(n);
    mode.reject_unknown_keys();
    model.dynamics.push_back(d);
  }
  modes.reject_unknown_keys();
  model.C = dynamics.matrix("C", p, n);
  model.process_noise_density = dynamics.matrix("process_noise_density", n, n);
  model.observation_noise = dynamics.matrix("observation_noise", p, p);
  const std::vector<double> mean = dynamics.numbers("initial_state_mean", n);
  model.initial_state_mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), n);
  model.initial_state_covariance = dynamics.matrix("initial_state_covariance", n, n);
}

}  // namespace

std::vector<ModeDynamics> impedance_mode_dynamics(const ImpedanceParameters& p, double object_mass,
                                                  const Eigen::Vector3d& bias_force_N) {
  std::vector<ModeDynamics> modes;
  for (int mode = 0; mode < 3; ++mode) {
    const bool held = mode != 0, both = mode == 2;
    const double mass = p.wam2_mass_kg + (held ? object_mass : 0.0) + (both ? p.wam1_mass_kg : 0.0);
    ModeDynamics d{Eigen::MatrixXd::Zero(6, 6), Eigen::MatrixXd::Zero(6, 6),
                   Eigen::VectorXd::Zero(6)};
    for (int i = 0; i < 3; ++i) {
      d.A(i, 3 + i) = 1.0;
      d.A(3 + i, i) =
          -(p.wam2_stiffness_N_per_m[i] + (both ? p.wam1_stiffness_N_per_m[i] : 0.0)) / mass;
      d.A(3 + i, 3 + i) =
          -(p.wam2_damping_N_s_per_m[i] + (both ? p.wam1_damping_N_s_per_m[i] : 0.0)) / mass;
      d.B(3 + i, 3 + i) = p.wam2_stiffness_N_per_m[i] / mass;        // K_P2 x_d2
      if (both) d.B(3 + i, i) = p.wam1_stiffness_N_per_m[i] / mass;  // K_P1 x_d1
      d.c(3 + i) = bias_force_N[i] / mass;
    }
    if (held) d.c(5) -= object_mass * p.gravity_m_per_s2 / mass;  // −m_obj g e_k
    modes.push_back(d);
  }
  return modes;
}

int PhaModel::mode_index(const std::string& name) const { return index_of(modes, name); }
int PhaModel::command_index(const std::string& name) const { return index_of(commands, name); }

PhaModel PhaModel::load(const std::string& path, std::optional<double> object_mass_kg) {
  return read(ConfigMap::load_file(path), object_mass_kg);
}

PhaModel PhaModel::read(const ConfigMap& root, std::optional<double> object_mass_kg) {
  PhaModel model;
  model.step_s = root.number("step_s", {1e-6, 1e3});
  model.command_window_steps = root.integer_or("command_window_steps", 10, {1, 1e6});
  model.modes = read_names(root, "modes");
  model.commands = root.has("commands") ? read_names(root, "commands") : std::vector<std::string>{};

  const ConfigMap dynamics = root.map("dynamics");
  const std::string type = dynamics.text("type");
  if (type == "impedance")
    build_impedance(model, dynamics, object_mass_kg);
  else if (type == "linear")
    build_linear(model, dynamics);
  else
    throw dynamics.error("type",
                         "unknown dynamics type '" + type + "'; expected impedance or linear");
  dynamics.reject_unknown_keys();
  check_symmetric(dynamics, "process_noise_density", model.process_noise_density, false);
  check_symmetric(dynamics, "observation_noise", model.observation_noise, true);
  check_symmetric(dynamics, "initial_state_covariance", model.initial_state_covariance, true);

  const int modes = model.mode_count();
  const ConfigMap transitions = root.map("transitions");
  model.transitions.assign(model.commands.size(), Eigen::MatrixXd::Identity(modes, modes));
  model.no_command_transition = Eigen::MatrixXd::Identity(modes, modes);
  for (const std::string& name : transitions.keys()) {
    if (name == "no_command") {
      model.no_command_transition = read_transition(transitions.map(name), model.modes);
      continue;
    }
    const int command = model.command_index(name);
    if (command < 0)
      throw transitions.error(name,
                              "unknown command '" + name + "'; known: " + joined(model.commands));
    const ConfigMap rows = transitions.map(name);
    model.transitions[command] = read_transition(rows, model.modes);
    rows.reject_unknown_keys();
  }

  model.initial_mode_probabilities = Eigen::VectorXd::Zero(modes);
  const ConfigMap initial = root.map("initial_mode_probabilities");
  double sum = 0.0;
  for (const std::string& name : initial.keys()) {
    const int mode = model.mode_index(name);
    if (mode < 0)
      throw initial.error(name, "unknown mode '" + name + "'; known: " + joined(model.modes));
    model.initial_mode_probabilities[mode] = initial.number(name, kProbability);
    sum += model.initial_mode_probabilities[mode];
  }
  if (std::abs(sum - 1.0) > kRowSumTolerance)
    throw root.error("initial_mode_probabilities",
                     "probabilities must sum to 1, they sum to " + std::to_string(sum));
  root.reject_unknown_keys();
  return model;
}

}  // namespace handover
