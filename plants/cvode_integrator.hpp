#pragma once
// A thin RAII wrapper over SUNDIALS CVODE for the plants: one integrator per trial (CVODE wants
// one SUNContext per thread), stop times at every discontinuity, re-initialisation after it.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/config_schema.hpp"

namespace handover {

struct IntegratorOptions {
  enum class Method { bdf, adams };
  Method method = Method::bdf;  // BDF: the grasp springs and smooth friction make plants stiff
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-9;
  double max_step_s = 0.0;  // 0: CVODE chooses
  long max_steps = 100000;  // per advance
};
const ConfigSchema<IntegratorOptions>& integrator_options_schema();

// The ODE ẏ = f(t, y); a dense Jacobian is optional (CVODE differences it otherwise).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual void derivative(double time_s, const double* state, double* derivative) const = 0;
  // Column-major size×size matrix ∂f/∂y; return false to let CVODE difference quotients.
  virtual bool jacobian(double time_s, const double* state, double* matrix) const;
};

// Totals since construction, over all restarts.
struct IntegratorStatistics {
  long steps = 0;
  long rhs_evaluations = 0;  // including those of difference-quotient Jacobians
  long jacobian_evaluations = 0;
  long reinitialisations = 0;
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(const OdeSystem& system, int size, const IntegratorOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Starts afresh at (time, state): after any discontinuity in f or a jump in the state.
  void reset(double time_s, const Eigen::VectorXd& state);
  // Integrates to exactly `time_s` without stepping past it; throws std::runtime_error on failure.
  void advance_to(double time_s);

  double time_s() const { return time_s_; }
  Eigen::Map<const Eigen::VectorXd> state() const;
  IntegratorStatistics statistics() const;

 private:
  struct Handles;
  std::unique_ptr<Handles> handles_;
  double time_s_ = 0.0;
  IntegratorStatistics before_last_reset_;  // CVODE's own counters restart with each reset
};

}  // namespace handover
