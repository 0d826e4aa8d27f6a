#pragma once
// Hand-checkable models for the estimator tests: one state x, observed directly, a drift per
// mode (ẋ = drift), one command with the given outcome matrix, step 1 s, Q_c = R = P₀ = 1.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "pha/model.hpp"

namespace handover {

inline PhaModel scalar_model(const std::vector<double>& drifts, const Eigen::MatrixXd& outcome,
                             const Eigen::VectorXd& prior, int window_steps) {
  PhaModel model;
  for (size_t m = 0; m < drifts.size(); ++m) {
    model.modes.push_back("mode" + std::to_string(m));
    model.dynamics.push_back({Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Zero(1, 0),
                              Eigen::VectorXd::Constant(1, drifts[m])});
  }
  model.commands = {"go"};
  model.state_names = {"x"};
  model.observation_columns = {"y"};
  model.C = Eigen::MatrixXd::Ones(1, 1);
  model.process_noise_density.assign(drifts.size(), Eigen::MatrixXd::Ones(1, 1));
  model.observation_noise = Eigen::MatrixXd::Ones(1, 1);
  model.transitions = {outcome};
  model.no_command_transition = Eigen::MatrixXd::Identity(drifts.size(), drifts.size());
  model.command_window_steps = window_steps;
  model.initial_mode_probabilities = prior;
  model.initial_state_mean = Eigen::VectorXd::Zero(1);
  model.initial_state_covariance = Eigen::MatrixXd::Ones(1, 1);
  model.step_s = 1.0;
  return model;
}

}  // namespace handover
