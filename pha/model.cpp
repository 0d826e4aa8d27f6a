#include "pha/model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/config_schema.hpp"
#include "core/impedance_parameters.hpp"
#include "pha/discretisation.hpp"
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

// Grows every mode's dynamics, the noise, the prior and the resets by `extra` states (zero
// dynamics, zero noise, the given prior variance).
void add_states(PhaModel& model, const std::vector<std::string>& names, double prior_variance) {
  const int n = model.state_size(), extra = static_cast<int>(names.size()), m = model.input_size();
  auto grow = [&](Eigen::MatrixXd& a, int rows, int cols) {
    Eigen::MatrixXd bigger = Eigen::MatrixXd::Zero(rows, cols);
    bigger.topLeftCorner(a.rows(), a.cols()) = a;
    a = bigger;
  };
  for (ModeDynamics& d : model.dynamics) {
    grow(d.A, n + extra, n + extra);
    grow(d.B, n + extra, m);
    d.c.conservativeResize(n + extra);
    d.c.tail(extra).setZero();
  }
  grow(model.C, model.observation_size(), n + extra);
  for (Eigen::MatrixXd& noise : model.process_noise_density) grow(noise, n + extra, n + extra);
  grow(model.initial_state_covariance, n + extra, n + extra);
  model.initial_state_covariance.diagonal().tail(extra).setConstant(prior_variance);
  model.initial_state_mean.conservativeResize(n + extra);
  model.initial_state_mean.tail(extra).setZero();
  for (std::optional<ModeReset>& reset : model.resets)
    if (reset) {
      grow(reset->R, n + extra, n + extra);
      reset->R.diagonal().tail(extra).setOnes();
      grow(reset->G, n + extra, m);
      reset->r.conservativeResize(n + extra);
      reset->r.tail(extra).setZero();
      grow(reset->Q, n + extra, n + extra);
    }
  for (const std::string& name : names) model.state_names.push_back(name);
}

// The mass each mode moves: WAM2's endpoint, with the object when it holds it, and WAM1's when
// both hold it (the arms and the object then move as one body).
double mode_mass_kg(const ImpedanceParameters& p, double object_mass, int mode) {
  return p.wam2_mass_kg + (mode != 0 ? object_mass : 0.0) + (mode == 2 ? p.wam1_mass_kg : 0.0);
}

// The impedance dynamics block as written (docs/model.md); the model is built from it below.
struct SigmaPair {
  double position_sigma_m = 0.0;
  double velocity_sigma_m_per_s = 0.0;
};

struct GraspOffsetBlock {
  enum class Prior { wam1_grip, coincident };
  Prior prior = Prior::wam1_grip;
  std::optional<double> sigma_m;  // required for wam1_grip; 0 for coincident when absent
};

struct BiasForceStateBlock {
  double sigma_N = 0.0;
  double random_walk_N2_per_s = 0.0;
};

struct ImpedanceBlock {
  std::string type;
  ImpedanceParameters impedance;
  std::optional<double> object_mass_kg;  // the --mass override may stand in for it
  std::optional<double> process_acceleration_density_m2_per_s3;
  std::optional<double> process_force_density_N2_s;
  Eigen::Vector3d bias_force_N = Eigen::Vector3d::Zero();
  SigmaPair observation_noise;
  SigmaPair initial_state;
  std::optional<GraspOffsetBlock> grasp_offset;
  std::optional<BiasForceStateBlock> bias_force_state;
};

const ConfigSchema<ImpedanceBlock>& impedance_block_schema() {
  static const ConfigSchema<SigmaPair> sigmas{
      field("position_sigma_m", &SigmaPair::position_sigma_m, kPositive),
      field("velocity_sigma_m_per_s", &SigmaPair::velocity_sigma_m_per_s, kPositive),
  };
  using G = GraspOffsetBlock;
  static const ConfigSchema<G> grasp_offset{
      {
          choice("prior", &G::prior,
                 {{"wam1_grip", G::Prior::wam1_grip}, {"coincident", G::Prior::coincident}}),
          field("sigma_m", &G::sigma_m, Presence::kOptional, kNonNegative),
      },
      [](const ConfigMap& map, const G& offset) {
        if (offset.prior == G::Prior::wam1_grip && !offset.sigma_m)
          throw map.error("sigma_m", "missing required field");
      }};
  using S = BiasForceStateBlock;
  static const ConfigSchema<S> bias_force_state{
      field("sigma_N", &S::sigma_N, kPositive),
      field("random_walk_N2_per_s", &S::random_walk_N2_per_s, Presence::kOptional, kNonNegative),
  };
  using B = ImpedanceBlock;
  static const ConfigSchema<B> schema{
      {
          field("type", &B::type),
          section("impedance", &B::impedance, impedance_parameters_schema()),
          field("object_mass_kg", &B::object_mass_kg, Presence::kOptional, kNonNegative),
          field("process_acceleration_density_m2_per_s3",
                &B::process_acceleration_density_m2_per_s3, Presence::kOptional, kNonNegative),
          field("process_force_density_N2_s", &B::process_force_density_N2_s, Presence::kOptional,
                kNonNegative),
          field("bias_force_N", &B::bias_force_N, Presence::kOptional),
          section("observation_noise", &B::observation_noise, sigmas),
          section("initial_state", &B::initial_state, sigmas),
          section("grasp_offset", &B::grasp_offset, grasp_offset),
          section("bias_force_state", &B::bias_force_state, bias_force_state),
      },
      [](const ConfigMap& map, const B& block) {
        const bool by_force = block.process_force_density_N2_s.has_value();
        if (by_force == block.process_acceleration_density_m2_per_s3.has_value())
          throw map.error(by_force ? "process_force_density_N2_s" : "type",
                          "give exactly one of process_acceleration_density_m2_per_s3 (the same "
                          "in every mode) and process_force_density_N2_s (through each mode's "
                          "mass)");
      }};
  return schema;
}

// The grasp as a mode-entry state (issue 17): in `both` WAM1's impedance force acts through the
// grasp it already had, K_P1 (x_d1 − x₁) with x₁ = x − d, so both's acceleration gains K_P1 d / M.
// The offset d = x − x₁ between WAM2's endpoint and WAM1's grip is set on entry to `both`:
// `wam1_grip`: d⁺ = x − x_d1 + (m_obj g / K_P1) e_z + N(0, σ²), WAM1 carrying the object alone at
// its sagged equilibrium (what the contact plant does); `coincident`: d⁺ = 0 exactly (the paper's
// eq. 6, the hands coincide: today's model).
void add_grasp_offset(PhaModel& model, const GraspOffsetBlock& offset, const ImpedanceParameters& p,
                      double object_mass) {
  const bool wam1_grip = offset.prior == GraspOffsetBlock::Prior::wam1_grip;
  const double sigma = offset.sigma_m.value_or(0.0);
  const int n = model.state_size();  // the offset's first index
  add_states(model, {"grasp_dx", "grasp_dy", "grasp_dz"}, sigma * sigma);
  const int both = 2;
  const double both_mass = mode_mass_kg(p, object_mass, both);
  for (int i = 0; i < 3; ++i)
    model.dynamics[both].A(3 + i, n + i) = p.wam1_stiffness_N_per_m[i] / both_mass;
  const int size = model.state_size(), m = model.input_size();
  for (const int from : {0, 1}) {
    ModeReset reset{Eigen::MatrixXd::Identity(size, size), Eigen::MatrixXd::Zero(size, m),
                    Eigen::VectorXd::Zero(size), Eigen::MatrixXd::Zero(size, size)};
    for (int i = 0; i < 3; ++i) {
      reset.R(n + i, n + i) = 0.0;
      if (wam1_grip) {
        reset.R(n + i, i) = 1.0;   // x
        reset.G(n + i, i) = -1.0;  // − x_d1
      }
      reset.Q(n + i, n + i) = sigma * sigma;
    }
    if (wam1_grip) reset.r(n + 2) = object_mass * p.gravity_m_per_s2 / p.wam1_stiffness_N_per_m[2];
    model.resets[from * 3 + both] = reset;
  }
}

// A constant force b on WAM2's endpoint (the per-trial gravity-compensation error) as a state
// instead of process noise: every mode's acceleration gains b / M, b ~ N(0, σ²) per axis, with an
// optional random walk.
void add_bias_force_state(PhaModel& model, const BiasForceStateBlock& bias,
                          const ImpedanceParameters& p, double object_mass) {
  const double sigma = bias.sigma_N, walk = bias.random_walk_N2_per_s;
  const int n = model.state_size();
  add_states(model, {"bias_fx", "bias_fy", "bias_fz"}, sigma * sigma);
  for (int mode = 0; mode < 3; ++mode)
    for (int i = 0; i < 3; ++i)
      model.dynamics[mode].A(3 + i, n + i) = 1.0 / mode_mass_kg(p, object_mass, mode);
  for (Eigen::MatrixXd& noise : model.process_noise_density)
    for (int i = 0; i < 3; ++i) noise(n + i, n + i) = walk;
}

// The process noise of each mode as an acceleration density (m²/s³): either one density for
// every mode, or a force disturbance density (N²·s, the unmodelled forces: friction, contact)
// that each mode's mass turns into an acceleration, q_F / M². A force moves the coupled arms
// and object of `both` less than WAM2's bare endpoint, so `both` expects quieter data.
std::vector<double> process_acceleration_densities(const ImpedanceBlock& block,
                                                   double object_mass) {
  const bool by_force = block.process_force_density_N2_s.has_value();
  std::vector<double> densities(3, by_force ? *block.process_force_density_N2_s
                                            : *block.process_acceleration_density_m2_per_s3);
  if (by_force)
    for (int mode = 0; mode < 3; ++mode) {
      const double mass = mode_mass_kg(block.impedance, object_mass, mode);
      densities[mode] /= mass * mass;
    }
  return densities;
}

// Eqs. 4-6 of the paper (x_d1 in eq. 6, docs/model.md erratum), per axis, state [x, ẋ] for x,y,z.
void build_impedance(PhaModel& model, const ConfigMap& dynamics,
                     std::optional<double> object_mass_kg) {
  if (model.modes != std::vector<std::string>{"empty", "WAM2", "both"})
    throw dynamics.error("type", "the impedance model's modes must be [empty, WAM2, both]");
  const ImpedanceBlock block = impedance_block_schema().read(dynamics);
  if (!object_mass_kg && !block.object_mass_kg)
    throw dynamics.error("object_mass_kg", "missing required field");
  const ImpedanceParameters& p = block.impedance;
  const double object_mass = object_mass_kg ? *object_mass_kg : *block.object_mass_kg;
  const std::vector<double> acceleration_density =
      process_acceleration_densities(block, object_mass);
  const double position_sigma = block.observation_noise.position_sigma_m;
  const double velocity_sigma = block.observation_noise.velocity_sigma_m_per_s;
  const double prior_position_sigma = block.initial_state.position_sigma_m;
  const double prior_velocity_sigma = block.initial_state.velocity_sigma_m_per_s;

  model.state_names = {"x", "y", "z", "vx", "vy", "vz"};
  model.input_columns = {"xd1_x", "xd1_y", "xd1_z", "xd2_x", "xd2_y", "xd2_z"};
  model.observation_columns = {"pos_x", "pos_y", "pos_z", "vel_x", "vel_y", "vel_z"};
  model.dynamics = impedance_mode_dynamics(p, object_mass, block.bias_force_N);
  model.C = Eigen::MatrixXd::Identity(6, 6);
  for (const double density : acceleration_density) {
    model.process_noise_density.push_back(Eigen::MatrixXd::Zero(6, 6));
    model.process_noise_density.back().diagonal().tail<3>().setConstant(density);
  }
  model.observation_noise = Eigen::MatrixXd::Zero(6, 6);
  model.observation_noise.diagonal() << Eigen::Vector3d::Constant(position_sigma * position_sigma),
      Eigen::Vector3d::Constant(velocity_sigma * velocity_sigma);
  model.initial_state_mean = Eigen::VectorXd::Zero(6);
  model.initial_state_covariance = Eigen::MatrixXd::Zero(6, 6);
  model.initial_state_covariance.diagonal()
      << Eigen::Vector3d::Constant(prior_position_sigma * prior_position_sigma),
      Eigen::Vector3d::Constant(prior_velocity_sigma * prior_velocity_sigma);
  model.resets.assign(9, std::nullopt);
  if (block.grasp_offset) add_grasp_offset(model, *block.grasp_offset, p, object_mass);
  if (block.bias_force_state) add_bias_force_state(model, *block.bias_force_state, p, object_mass);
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
  model.process_noise_density.assign(model.modes.size(),
                                     dynamics.matrix("process_noise_density", n, n));
  model.observation_noise = dynamics.matrix("observation_noise", p, p);
  const std::vector<double> mean = dynamics.numbers("initial_state_mean", n);
  model.initial_state_mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), n);
  model.initial_state_covariance = dynamics.matrix("initial_state_covariance", n, n);
  model.resets.assign(model.modes.size() * model.modes.size(), std::nullopt);
  if (!dynamics.has("resets")) return;
  // resets: {to_mode: {from: [modes] (default: every other), R, G, r, Q (defaults I, 0, 0, 0)}}
  const ConfigMap resets = dynamics.map("resets");
  for (const std::string& to_name : resets.keys()) {
    const int to = index_of(model.modes, to_name);
    if (to < 0)
      throw resets.error(to_name, "unknown mode '" + to_name + "'; known: " + joined(model.modes));
    const ConfigMap entry = resets.map(to_name);
    ModeReset reset;
    reset.R = entry.has("R") ? entry.matrix("R", n, n) : Eigen::MatrixXd::Identity(n, n);
    reset.G = entry.has("G") ? entry.matrix("G", n, m) : Eigen::MatrixXd::Zero(n, m);
    reset.r =
        entry.has("r")
            ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(entry.numbers("r", n).data(), n))
            : Eigen::VectorXd::Zero(n);
    reset.Q = entry.has("Q") ? entry.matrix("Q", n, n) : Eigen::MatrixXd::Zero(n, n);
    check_symmetric(entry, "Q", reset.Q, false);
    std::vector<std::string> from_names;
    if (entry.has("from"))
      from_names = read_names(entry, "from");
    else
      for (const std::string& name : model.modes)
        if (name != to_name) from_names.push_back(name);
    for (const std::string& from_name : from_names) {
      const int from = index_of(model.modes, from_name);
      if (from < 0)
        throw entry.error("from",
                          "unknown mode '" + from_name + "'; known: " + joined(model.modes));
      if (from == to)
        throw entry.error("from", "a mode's stay keeps its state; a reset needs from ≠ to");
      model.resets[from * model.modes.size() + to] = reset;
    }
    entry.reject_unknown_keys();
  }
  resets.reject_unknown_keys();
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

std::vector<FieldDescription> impedance_dynamics_fields() {
  return impedance_block_schema().fields();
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
  for (const Eigen::MatrixXd& noise : model.process_noise_density)
    check_symmetric(dynamics, "process_noise_density", noise, false);
  check_symmetric(dynamics, "observation_noise", model.observation_noise, true);
  // Semi-definite: a state may be known exactly (a mode-entry state before its entry); the
  // observation noise keeps every innovation covariance definite.
  check_symmetric(dynamics, "initial_state_covariance", model.initial_state_covariance, false);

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
  using V = ModelValidity;
  static const ConfigSchema<V> validity{
      field("window_steps", &V::window_steps, Presence::kOptional, {1, 1e6}),
      field("false_alarm_probability", &V::false_alarm_probability, Presence::kOptional,
            {1e-12, 0.5}),
  };
  if (root.has("model_validity")) validity.read_into(root.map("model_validity"), model.validity);
  root.reject_unknown_keys();
  try {
    require_supported_blocks(model);
  } catch (const std::invalid_argument& error) {
    throw root.error("dynamics", error.what());
  }
  return model;
}

const ModeReset* PhaModel::reset(int from, int to) const {
  if (from == to || resets.empty()) return nullptr;
  const std::optional<ModeReset>& r = resets[static_cast<size_t>(from) * modes.size() + to];
  return r ? &*r : nullptr;
}

}  // namespace handover
