#include "core/levenberg_marquardt.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace handover {
namespace {

Eigen::MatrixXd forward_difference_jacobian(const ResidualFunction& residuals,
                                            const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                                            double relative_step) {
  Eigen::MatrixXd jacobian(r.size(), x.size());
  Eigen::VectorXd shifted = x;
  for (int i = 0; i < x.size(); ++i) {
    const double h = relative_step * std::max(std::abs(x[i]), 1.0);
    shifted[i] = x[i] + h;
    jacobian.col(i) = (residuals(shifted) - r) / h;
    shifted[i] = x[i];
  }
  return jacobian;
}

}  // namespace

LevenbergMarquardtSummary levenberg_marquardt(const ResidualFunction& residuals,
                                              const Eigen::VectorXd& initial,
                                              const LevenbergMarquardtOptions& options) {
  LevenbergMarquardtSummary s;
  s.parameters = initial;
  s.residuals = residuals(initial);
  if (s.residuals.size() < initial.size())
    throw std::invalid_argument("least squares needs at least as many residuals as parameters");
  if (!s.residuals.allFinite())
    throw std::invalid_argument("residuals are not finite at the start");
  s.initial_cost = s.final_cost = 0.5 * s.residuals.squaredNorm();
  s.jacobian =
      forward_difference_jacobian(residuals, s.parameters, s.residuals, options.difference_step);
  Eigen::MatrixXd normal = s.jacobian.transpose() * s.jacobian;
  Eigen::VectorXd gradient = s.jacobian.transpose() * s.residuals;
  double damping = options.initial_damping * normal.diagonal().maxCoeff();
  s.termination = "iteration limit";
  for (s.iterations = 1; s.iterations <= options.max_iterations; ++s.iterations) {
    // Marquardt: damp each direction by its own curvature, so the scales of θ do not matter.
    Eigen::MatrixXd damped = normal;
    damped.diagonal() += damping * normal.diagonal().cwiseMax(1e-300);
    const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
    const Eigen::VectorXd candidate = s.parameters + step;
    const Eigen::VectorXd candidate_residuals = residuals(candidate);
    const double candidate_cost = candidate_residuals.allFinite()
                                      ? 0.5 * candidate_residuals.squaredNorm()
                                      : std::numeric_limits<double>::infinity();
    if (candidate_cost < s.final_cost) {
      const double decrease = s.final_cost - candidate_cost;
      s.parameters = candidate;
      s.residuals = candidate_residuals;
      const double previous_cost = s.final_cost;
      s.final_cost = candidate_cost;
      damping = std::max(damping / 3.0, 1e-15);
      s.jacobian = forward_difference_jacobian(residuals, s.parameters, s.residuals,
                                               options.difference_step);
      normal = s.jacobian.transpose() * s.jacobian;
      gradient = s.jacobian.transpose() * s.residuals;
      if (decrease <= options.relative_cost_tolerance * previous_cost) {
        s.converged = true, s.termination = "cost converged";
        break;
      }
    } else {
      damping *= 4.0;
    }
    if (step.norm() <=
        options.relative_step_tolerance * (s.parameters.norm() + options.relative_step_tolerance)) {
      s.converged = true, s.termination = "step converged";
      break;
    }
  }
  s.iterations = std::min(s.iterations, options.max_iterations);
  return s;
}

Eigen::MatrixXd LevenbergMarquardtSummary::covariance() const {
  const double degrees_of_freedom = static_cast<double>(residuals.size() - parameters.size());
  const double variance =
      degrees_of_freedom > 0 ? residuals.squaredNorm() / degrees_of_freedom : 0.0;
  const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
  return variance * normal.ldlt().solve(Eigen::MatrixXd::Identity(normal.rows(), normal.cols()));
}

Eigen::VectorXd LevenbergMarquardtSummary::standard_errors() const {
  return covariance().diagonal().cwiseMax(0.0).cwiseSqrt();
}

std::string LevenbergMarquardtSummary::BriefReport() const {
  std::ostringstream text;
  text.precision(6);
  text << "Levenberg-Marquardt: " << termination << " after " << iterations << " iterations, cost "
       << initial_cost << " -> " << final_cost << " (" << residuals.size() << " residuals, "
       << parameters.size() << " parameters).";
  return text.str();
}

}  // namespace handover
