#include "pha/discretisation.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace handover {
namespace {

// Union-find over states (0..n-1) and observations (n..n+p-1).
class Components {
 public:
  explicit Components(int size) : parent_(size) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int i) { return parent_[i] == i ? i : parent_[i] = find(parent_[i]); }
  void join(int a, int b) { parent_[find(a)] = find(b); }

 private:
  std::vector<int> parent_;
};

BlockMatrix slice(const Eigen::MatrixXd& m, const std::vector<int>& rows,
                  const std::vector<int>& cols) {
  BlockMatrix out(rows.size(), cols.size());
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < cols.size(); ++c) out(r, c) = m(rows[r], cols[c]);
  return out;
}

// Equal to round-off: the same sizes, every element within 1e-12 of the larger magnitude. The
// axes of an isotropic model differ in the last bits only (one matrix exponential of all states).
bool same_matrices(const std::vector<BlockMatrix>& a, const std::vector<BlockMatrix>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const BlockMatrix& x, const BlockMatrix& y) {
                      if (x.rows() != y.rows() || x.cols() != y.cols()) return false;
                      const double tolerance = 1e-12;
                      return ((x - y).cwiseAbs().array() <=
                              tolerance * x.cwiseAbs().cwiseMax(y.cwiseAbs()).array())
                          .all();
                    });
}

bool same_covariance_recursion(const StateBlock& a, const StateBlock& b) {
  return same_matrices({a.C, a.R, a.initial_covariance}, {b.C, b.R, b.initial_covariance}) &&
         same_matrices(a.Ad, b.Ad) && same_matrices(a.Qd, b.Qd) &&
         same_matrices(a.reset_R, b.reset_R) && same_matrices(a.reset_Q, b.reset_Q);
}

}  // namespace

DiscreteMode discretise_mode(const ModeDynamics& dynamics, const Eigen::MatrixXd& noise_density,
                             double step_s) {
  const int n = dynamics.A.rows(), m = dynamics.B.cols();
  // exp([A B c; 0 0 0] Δt) = [Ad Bd cd; 0 I 0; 0 0 1] under a zero-order hold on u.
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m + 1, n + m + 1);
  augmented.topLeftCorner(n, n) = dynamics.A;
  augmented.block(0, n, n, m) = dynamics.B;
  augmented.block(0, n + m, n, 1) = dynamics.c;
  const Eigen::MatrixXd propagated = (augmented * step_s).exp();
  DiscreteMode mode;
  mode.Ad = propagated.topLeftCorner(n, n);
  mode.Bd = propagated.block(0, n, n, m);
  mode.cd = propagated.block(0, n + m, n, 1);
  // Van Loan: exp([−A Q_c; 0 Aᵀ] Δt) = [· G12; 0 G22], Ad = G22ᵀ, Qd = G22ᵀ G12.
  Eigen::MatrixXd van_loan = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  van_loan.topLeftCorner(n, n) = -dynamics.A;
  van_loan.topRightCorner(n, n) = noise_density;
  van_loan.bottomRightCorner(n, n) = dynamics.A.transpose();
  const Eigen::MatrixXd g = (van_loan * step_s).exp();
  mode.Qd = g.bottomRightCorner(n, n).transpose() * g.topRightCorner(n, n);
  mode.Qd = 0.5 * (mode.Qd + mode.Qd.transpose());  // symmetric to the last bit
  return mode;
}

std::vector<std::pair<std::vector<int>, std::vector<int>>> independent_blocks(
    const PhaModel& model) {
  const int n = model.state_size(), p = model.observation_size();
  Components components(n + p);
  auto couple_states = [&](const Eigen::MatrixXd& m) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (m(i, j) != 0.0) components.join(i, j);
  };
  for (const ModeDynamics& d : model.dynamics) couple_states(d.A);
  for (const Eigen::MatrixXd& noise : model.process_noise_density) couple_states(noise);
  couple_states(model.initial_state_covariance);
  for (const auto& reset : model.resets)
    if (reset) {
      couple_states(reset->R);
      couple_states(reset->Q);
    }
  for (int r = 0; r < p; ++r) {
    for (int i = 0; i < n; ++i)
      if (model.C(r, i) != 0.0) components.join(n + r, i);
    for (int s = 0; s < p; ++s)
      if (model.observation_noise(r, s) != 0.0) components.join(n + r, n + s);
  }
  std::vector<std::pair<std::vector<int>, std::vector<int>>> blocks;
  std::vector<int> block_of_root(n + p, -1);
  for (int i = 0; i < n + p; ++i) {
    const int root = components.find(i);
    if (block_of_root[root] < 0) {
      block_of_root[root] = static_cast<int>(blocks.size());
      blocks.emplace_back();
    }
    auto& block = blocks[block_of_root[root]];
    (i < n ? block.first : block.second).push_back(i < n ? i : i - n);
  }
  // Observations that see no state carry no information about it: drop such blocks.
  std::erase_if(blocks, [](const auto& block) { return block.first.empty(); });
  return blocks;
}

void require_supported_blocks(const PhaModel& model) {
  const auto groups = independent_blocks(model);
  if (groups.size() > static_cast<size_t>(kMaxBlocks))
    throw std::invalid_argument("model has " + std::to_string(groups.size()) +
                                " independent blocks; at most " + std::to_string(kMaxBlocks));
  for (const auto& [states, observations] : groups)
    if (states.size() > static_cast<size_t>(kMaxBlockSize) ||
        observations.size() > static_cast<size_t>(kMaxBlockSize))
      throw std::invalid_argument("model has a block of " + std::to_string(states.size()) +
                                  " coupled states and " + std::to_string(observations.size()) +
                                  " observations; at most " + std::to_string(kMaxBlockSize) +
                                  " of each are supported");
}

DiscreteModel discretise(const PhaModel& model) {
  DiscreteModel discrete{model, {}, {}};
  for (size_t mode = 0; mode < model.dynamics.size(); ++mode)
    discrete.modes.push_back(
        discretise_mode(model.dynamics[mode], model.process_noise_density[mode], model.step_s));
  require_supported_blocks(model);
  for (const auto& [states, observations] : independent_blocks(model)) {
    StateBlock block;
    block.states = states;
    block.observations = observations;
    block.C = slice(model.C, observations, states);
    block.R = slice(model.observation_noise, observations, observations);
    block.initial_covariance = slice(model.initial_state_covariance, states, states);
    for (const DiscreteMode& mode : discrete.modes) {
      block.Ad.push_back(slice(mode.Ad, states, states));
      block.Qd.push_back(slice(mode.Qd, states, states));
    }
    const size_t transitions = model.modes.size() * model.modes.size();
    block.reset_R.resize(transitions);
    block.reset_Q.resize(transitions);
    for (size_t t = 0; t < transitions && !model.resets.empty(); ++t)
      if (model.resets[t]) {
        block.reset_R[t] = slice(model.resets[t]->R, states, states);
        block.reset_Q[t] = slice(model.resets[t]->Q, states, states);
      }
    for (size_t earlier = 0; earlier < discrete.blocks.size() && block.same_covariance_as < 0;
         ++earlier)
      if (same_covariance_recursion(block, discrete.blocks[earlier]))
        block.same_covariance_as = static_cast<int>(earlier);
    discrete.blocks.push_back(std::move(block));
  }
  return discrete;
}

}  // namespace handover
