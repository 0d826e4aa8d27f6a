#pragma once
// A probabilistic hybrid automaton (paper Sec. 4.1): named modes, each with continuous-time
// linear dynamics ẋ = A x + B u + c, one observation model y = C x + v, Gaussian process and
// observation noise, mode transitions guarded by discrete commands, and optional resets (jump
// maps) x⁺ = R x + G u + r + w, w ~ N(0, Q), applied when a transition enters a mode. Loaded and
// validated once; constant afterwards (as MuJoCo's mjModel).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/config_schema.hpp"

namespace handover {

struct ModeDynamics {
  Eigen::MatrixXd A;  // n×n
  Eigen::MatrixXd B;  // n×m
  Eigen::VectorXd c;  // n
};

// The jump map of a transition from one mode into another (hybrid automata's reset): applied to
// the state at the start of the first step in the new mode, before that mode's prediction.
struct ModeReset {
  Eigen::MatrixXd R;  // n×n
  Eigen::MatrixXd G;  // n×m, on the input held over the step
  Eigen::VectorXd r;  // n
  Eigen::MatrixXd Q;  // n×n, added covariance (positive semi-definite)
};

// The model-validity test every estimator runs (estimator.hpp): each hypothesis carries an
// exponentially weighted sum of its normalised innovations squared over about `window_steps`
// steps; the data are unexplained at a step when even the best-fitting hypothesis's sum exceeds
// the (1 − false_alarm_probability) quantile of its distribution under the model.
struct ModelValidity {
  int window_steps = 10;
  double false_alarm_probability = 1e-3;
};

struct PhaModel {
  std::vector<std::string> modes;
  std::vector<std::string> commands;                   // discrete commands the trace may carry
  std::vector<std::string> state_names;                // n
  std::vector<std::string> input_columns;              // m trace columns, zero-order held per step
  std::vector<std::string> observation_columns;        // p trace columns
  std::vector<ModeDynamics> dynamics;                  // one per mode
  Eigen::MatrixXd C;                                   // p×n
  std::vector<Eigen::MatrixXd> process_noise_density;  // per mode: n×n, continuous-time Q_c
  Eigen::MatrixXd observation_noise;                   // p×p, R
  // transitions[c](from, to): the outcome distribution of command c, applied once per command
  // at a step unknown inside its window of `command_window_steps` steps (docs/model.md).
  std::vector<Eigen::MatrixXd> transitions;
  // Per-step Markov matrix on steps without a command (identity: modes stay).
  Eigen::MatrixXd no_command_transition;
  // resets[from * modes + to]: the jump map of the transition from → to (from ≠ to), if any.
  std::vector<std::optional<ModeReset>> resets;
  ModelValidity validity;
  int command_window_steps = 10;
  Eigen::VectorXd initial_mode_probabilities;
  // Prior of the continuous state before the first observation: mean and covariance.
  Eigen::VectorXd initial_state_mean;
  Eigen::MatrixXd initial_state_covariance;
  double step_s = 0.1;

  int mode_count() const { return static_cast<int>(modes.size()); }
  int state_size() const { return static_cast<int>(state_names.size()); }
  int input_size() const { return static_cast<int>(input_columns.size()); }
  int observation_size() const { return static_cast<int>(observation_columns.size()); }
  int mode_index(const std::string& name) const;     // -1 if unknown
  int command_index(const std::string& name) const;  // -1 if unknown
  // The reset of the transition from → to, null when it keeps the state (always for from = to).
  const ModeReset* reset(int from, int to) const;

  // Loads a model file. `object_mass_kg`, when given, overrides the impedance model's object
  // mass (the estimator, like the paper's, knows the object it is handed).
  static PhaModel load(const std::string& path, std::optional<double> object_mass_kg = {});
  static PhaModel read(const ConfigMap& root, std::optional<double> object_mass_kg = {});
};

// The keys of an impedance model's `dynamics:` block, for the configuration reference.
std::vector<FieldDescription> impedance_dynamics_fields();

}  // namespace handover
