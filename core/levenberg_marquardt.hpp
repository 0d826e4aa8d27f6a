#pragma once
// Nonlinear least squares, min ½‖r(θ)‖², by Levenberg–Marquardt with a forward-difference
// Jacobian and Marquardt's diagonal scaling; standard errors from the Jacobian at the optimum.
// Options in, Summary out (as Ceres).
#include <Eigen/Core>
#include <functional>
#include <string>

namespace handover {

struct LevenbergMarquardtOptions {
  int max_iterations = 200;
  double initial_damping = 1e-3;           // λ relative to the largest diagonal entry of JᵀJ
  double relative_step_tolerance = 1e-10;  // stop when ‖Δθ‖ ≤ this · (‖θ‖ + this)
  double relative_cost_tolerance = 1e-14;  // stop when the cost falls by less than this, relatively
  double difference_step = 1e-6;           // forward difference: h = this · max(|θ_i|, 1)
};

struct LevenbergMarquardtSummary {
  Eigen::VectorXd parameters;
  Eigen::VectorXd residuals;
  Eigen::MatrixXd jacobian;   // at the optimum
  double initial_cost = 0.0;  // ½‖r‖²
  double final_cost = 0.0;
  int iterations = 0;
  bool converged = false;
  std::string termination;

  // σ̂² (JᵀJ)⁻¹ with σ̂² = ‖r‖² / (residuals − parameters): the parameters' covariance when the
  // residuals are independent with a common (unknown) variance.
  Eigen::MatrixXd covariance() const;
  Eigen::VectorXd standard_errors() const;
  std::string BriefReport() const;
};

using ResidualFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd& parameters)>;

LevenbergMarquardtSummary levenberg_marquardt(const ResidualFunction& residuals,
                                              const Eigen::VectorXd& initial_parameters,
                                              const LevenbergMarquardtOptions& options = {});

}  // namespace handover
