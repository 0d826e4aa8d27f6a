#pragma once
// Exact zero-order-hold discretisation of a PhaModel at its step: the matrix exponential of the
// augmented system [A B c; 0 0 0] for the inputs, Van Loan's method for the process noise.
// The state splits into independent blocks (for eqs. 4-6: one per axis, given the mode), each
// filtered on its own with small fixed-capacity matrices that never touch the heap.
#include <Eigen/Core>
#include <vector>

#include "pha/model.hpp"

namespace handover {

inline constexpr int kMaxBlockSize = 6;  // states or observations in one independent block
inline constexpr int kMaxBlocks = 6;

using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBlockSize, 1>;
using BlockMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBlockSize, kMaxBlockSize>;

struct DiscreteMode {
  Eigen::MatrixXd Ad;  // x_{k+1} = Ad x_k + Bd u_k + cd + w_k,  w_k ~ N(0, Qd)
  Eigen::MatrixXd Bd;
  Eigen::VectorXd cd;
  Eigen::MatrixXd Qd;
};

// States and observations coupled with each other and with nothing else.
struct StateBlock {
  std::vector<int> states;
  std::vector<int> observations;
  BlockMatrix C;                // observations × states of this block
  BlockMatrix R;                // observation noise of this block
  std::vector<BlockMatrix> Ad;  // per mode
  std::vector<BlockMatrix> Qd;  // per mode
  BlockMatrix initial_covariance;
  // Per transition from * modes + to with a reset: its R and Q on this block (empty otherwise).
  std::vector<BlockMatrix> reset_R;
  std::vector<BlockMatrix> reset_Q;
  // An earlier block with the same C, R, prior covariance, Ad and Qd of every mode and reset R
  // and Q of every transition, to round-off (the axes of an isotropic model), or −1: filtered
  // alike, the two have the same covariance at every step until a moment match mixes in means.
  int same_covariance_as = -1;
};

struct DiscreteModel {
  PhaModel model;
  std::vector<DiscreteMode> modes;
  std::vector<StateBlock> blocks;
};

// Throws InputError-free std::invalid_argument for models whose blocks exceed the capacity.
DiscreteModel discretise(const PhaModel& model);

// One mode over one step Δt with input u held: exported for tests and the comparison tools.
DiscreteMode discretise_mode(const ModeDynamics& dynamics, const Eigen::MatrixXd& noise_density,
                             double step_s);

// Groups states (and observations) into independent blocks from the sparsity of every mode's
// A, of Q_c, C, R, the prior covariance and every reset's R and Q (a reset may not couple
// blocks: it is applied block by block).
std::vector<std::pair<std::vector<int>, std::vector<int>>> independent_blocks(
    const PhaModel& model);

// Throws std::invalid_argument naming the limit when the model's blocks are more than
// kMaxBlocks or one holds more than kMaxBlockSize states or observations (what the estimators'
// fixed-size storage supports); PhaModel::read calls it, so a model file learns it at its line.
void require_supported_blocks(const PhaModel& model);

}  // namespace handover
