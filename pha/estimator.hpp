#pragma once
// The hybrid estimators behind one interface. Each reads only commands, inputs and
// observations (never a plant), and differs from the others only in how it keeps hypotheses.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "pha/discretisation.hpp"
#include "pha/kalman.hpp"
#include "pha/mode_transitions.hpp"

namespace handover {

// The continuous state of one hypothesis: a Gaussian per independent block.
struct HybridGaussian {
  std::array<BlockGaussian, kMaxBlocks> blocks;
};

// One mode trajectory: its current mode, log posterior weight, the probability that the current
// command's outcome is still to come (carried inside the hypothesis, docs/model.md), and its
// Gaussian.
struct Hypothesis {
  int mode = 0;
  double log_weight = 0.0;
  double pending = 0.0;
  HybridGaussian gaussian;
  uint64_t recent_modes = 0;  // kbest-merge: the last modes, base-(mode count) digits
  // Model validity: exponentially weighted sum of this trajectory's normalised innovations
  // squared, s ← λ s + NIS, λ = 1 − 1/window (PhaModel::validity); merged by weight.
  double fit = 0.0;
};

// Why a step re-initialised from its observation instead of keeping the filter's result
// (numerical guards, checked after every step).
enum class Recovery {
  none,
  likelihood_underflow,  // every hypothesis gave the observation a likelihood that underflows
  covariance_lost,       // a hypothesis's covariance stopped being positive definite
  non_finite_estimate,   // the mode probabilities, mean or covariance held NaN or infinity
};
const char* to_string(Recovery recovery);

struct EstimateStep {
  int map_mode = 0;                    // argmax of the mode marginals
  Eigen::VectorXd mode_probabilities;  // marginal probability of each mode
  Eigen::VectorXd state_mean;          // MMSE estimate of the continuous state
  Eigen::MatrixXd state_covariance;    // its covariance (mixture, spread of means included)
  double captured_mass = 1.0;          // share of all successors' weight the kept hypotheses hold
  int hypotheses = 0;
  Recovery recovered = Recovery::none;  // this step re-initialised from its observation
  // Model validity: the smallest windowed NIS sum over the hypotheses held (the best-fitting
  // one), its threshold (the 1 − α quantile of that sum under the model: scaled χ²), and
  // whether any hypothesis explains the recent observations (model_fit ≤ threshold).
  double model_fit = 0.0;
  double model_fit_threshold = 0.0;
  bool model_explains_data = true;
};

// The threshold of the windowed NIS sum s = Σᵢ λⁱ NISᵢ, NISᵢ ~ χ²(p) independent: s ≈ c χ²(ν)
// with c = 1/(1 + λ), ν = p (1 + λ)/(1 − λ) (matching mean and variance); its 1 − α quantile.
double windowed_nis_threshold(int observation_size, int window_steps,
                              double false_alarm_probability);

// When a command's single outcome falls inside its window (docs/model.md): with N = the model's
// window length in steps, the j-th step of a command's run (j = 0..N−1) takes the outcome
// with hazard 1/(N − j), so that the outcome step is uniform over the window.
class CommandClock {
 public:
  explicit CommandClock(int window_steps) : window_steps_(window_steps) {}
  void reset() {
    previous_ = -1;
    step_in_run_ = 0;
  }
  // Registers the command in force over the coming step (−1: none): whether a new run starts
  // and the hazard of a pending outcome at this step.
  StepCommand advance(int command);

 private:
  int window_steps_;
  int previous_ = -1;
  int step_in_run_ = 0;
};

// What make_estimator passes on; each estimator reads the fields it needs.
struct EstimatorOptions {
  int k = 20;                     // kbest, kbest-merge: hypotheses kept per step
  int merge_history_steps = 2;    // kbest-merge: earlier modes two trajectories must share to merge
  bool fixed_size_blocks = true;  // fixed-size Kalman arithmetic for 2-state blocks (the fast path)
};

class HybridEstimator {
 public:
  // `fixed_size_blocks`: filter blocks of 2 states and 2 observations with fixed-size matrices
  // (same arithmetic, about twice as fast); false keeps the general path everywhere.
  HybridEstimator(const DiscreteModel& model, bool fixed_size_blocks);
  virtual ~HybridEstimator() = default;

  // Conditions the prior on the first observation.
  void initialise(const Eigen::Ref<const Eigen::VectorXd>& observation);
  // One step of Δt: `command` (model index, −1 for none) and `input` u held over the step,
  // then the observation at its end. A step whose result is numerically broken (see Recovery)
  // is replaced by the prior conditioned on this observation, with the mode probabilities of
  // the step before; estimate().recovered says so and why.
  void step(int command, const Eigen::Ref<const Eigen::VectorXd>& input,
            const Eigen::Ref<const Eigen::VectorXd>& observation);
  const EstimateStep& estimate() const { return estimate_; }
  const DiscreteModel& model() const { return model_; }
  virtual std::string name() const = 0;

 protected:
  // Predicts one hypothesis's Gaussian in `mode` with this step's forcing and conditions it on
  // the observation; returns the log-likelihood (and notes it for the numerical guards) and
  // adds the step's NIS to `fit` (s ← λ s + NIS).
  double propagate(HybridGaussian& gaussian, int mode, double& fit);
  // Applies the model's reset of the transition from → to (none when from = to or the model
  // has none) with this step's input: x⁺ = R x + G u + r, P⁺ = R P Rᵀ + Q, block by block.
  void apply_reset(HybridGaussian& gaussian, int from, int to) const;
  bool has_reset(int from, int to) const { return model_.model.reset(from, to) != nullptr; }
  // For estimators that never moment-match: blocks filtered alike (StateBlock::same_covariance_as)
  // then hold equal covariances, so propagate() computes each such covariance once.
  void share_equal_covariances() { share_covariances_ = true; }
  // Room for summarising this many hypotheses without allocating.
  void reserve_summary(size_t hypotheses) { weights_.reserve(hypotheses); }
  // Fills the estimate from hypotheses whose weights are normalised (they sum to 1).
  void summarise(std::span<const Hypothesis> hypotheses, double captured_mass);

  const DiscreteModel& model_;
  CommandClock clock_;
  EstimateStep estimate_;

 private:
  // Starts from `gaussian` in each mode of nonzero probability (they sum to 1), in mode m with
  // probability outcome_pending[m] that the current command's outcome is still to come.
  virtual void do_initialise(const HybridGaussian& gaussian,
                             const Eigen::VectorXd& mode_probabilities,
                             const Eigen::VectorXd& outcome_pending) = 0;
  virtual void do_step(int command) = 0;

  // The prior conditioned on `observation`, block by block.
  HybridGaussian condition_prior(const Eigen::Ref<const Eigen::VectorXd>& observation) const;
  Recovery diagnose() const;
  template <int States, int Observations>
  double propagate_sized(HybridGaussian& gaussian, int mode, double& fit);
  void recover(Recovery reason, const Eigen::Ref<const Eigen::VectorXd>& observation);

  bool fixed_size_blocks_;
  bool share_covariances_ = false;
  std::array<KalmanGain, kMaxBlocks> gains_;  // scratch for propagate(): per block this step
  double fit_decay_ = 0.9;                    // λ of the windowed NIS
  std::vector<BlockVector> forcing_;          // per mode and block: Bd u + cd for this step
  std::vector<BlockVector> reset_offset_;     // per transition and block: G u + r for this step
  std::array<BlockVector, kMaxBlocks> observation_;
  Eigen::VectorXd deviation_, weighted_deviation_;  // scratch for summarise()
  std::vector<double> weights_;  // scratch for summarise(): exp of each log weight
  // Per mode, the probability that the current command's outcome is still to come (filled by
  // summarise, zero after initialise): what a recovery must keep besides the marginals.
  Eigen::VectorXd outcome_pending_;
  // Numerical guards over the current step.
  Eigen::VectorXd previous_mode_probabilities_;
  Eigen::VectorXd previous_outcome_pending_;
  double best_log_likelihood_ = 0.0;
  bool covariance_lost_ = false;
};

// log(Σ exp(values)) without overflow.
double log_sum_exp(const double* values, size_t count);

// The names make_estimator knows.
inline constexpr std::array<const char*, 5> kEstimatorNames = {"kbest", "kbest-merge", "imm",
                                                               "gpb2", "exact"};

// Creates an estimator by name: "kbest" (k trajectories), "kbest-merge" (k trajectories, those
// with the same recent modes merged), "imm", "gpb2" or "exact" (short horizons only).
std::unique_ptr<HybridEstimator> make_estimator(const std::string& name, const DiscreteModel& model,
                                                const EstimatorOptions& options = {});

}  // namespace handover
