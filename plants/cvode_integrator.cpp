#include "plants/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover {
namespace {

int rhs_trampoline(realtype t, N_Vector y, N_Vector ydot, void* user) {
  const auto* system = static_cast<const OdeSystem*>(user);
  system->derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int jacobian_trampoline(realtype t, N_Vector y, N_Vector, SUNMatrix jacobian, void* user, N_Vector,
                        N_Vector, N_Vector) {
  const auto* system = static_cast<const OdeSystem*>(user);
  system->jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(jacobian));
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODE ") + what + " failed (flag " +
                             std::to_string(flag) + ")");
}

}  // namespace

bool OdeSystem::jacobian(double, const double*, double*) const { return false; }

const ConfigSchema<IntegratorOptions>& integrator_options_schema() {
  using O = IntegratorOptions;
  static const ConfigSchema<O> schema{
      choice("method", &O::method, {{"bdf", O::Method::bdf}, {"adams", O::Method::adams}},
             Presence::kOptional),
      field("relative_tolerance", &O::relative_tolerance, Presence::kOptional, {1e-14, 1e-2}),
      field("absolute_tolerance", &O::absolute_tolerance, Presence::kOptional, {1e-16, 1e-2}),
      field("max_step_s", &O::max_step_s, Presence::kOptional, kNonNegative),
      field("max_steps", &O::max_steps, Presence::kOptional, {1, 1e9}),
  };
  return schema;
}

struct CvodeIntegrator::Handles {
  SUNContext context = nullptr;
  N_Vector state = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  ~Handles() {
    if (memory) CVodeFree(&memory);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (state) N_VDestroy(state);
    if (context) SUNContext_Free(&context);
  }
};

CvodeIntegrator::CvodeIntegrator(const OdeSystem& system, int size,
                                 const IntegratorOptions& options)
    : handles_(std::make_unique<Handles>()) {
  Handles& h = *handles_;
  check(SUNContext_Create(nullptr, &h.context), "SUNContext_Create");
  h.state = N_VNew_Serial(size, h.context);
  N_VConst(0.0, h.state);
  h.memory =
      CVodeCreate(options.method == IntegratorOptions::Method::bdf ? CV_BDF : CV_ADAMS, h.context);
  if (!h.state || !h.memory) throw std::runtime_error("CVODE: out of memory");
  check(CVodeInit(h.memory, rhs_trampoline, 0.0, h.state), "CVodeInit");
  check(CVodeSetUserData(h.memory, const_cast<OdeSystem*>(&system)), "CVodeSetUserData");
  check(CVodeSStolerances(h.memory, options.relative_tolerance, options.absolute_tolerance),
        "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(h.memory, options.max_steps), "CVodeSetMaxNumSteps");
  if (options.max_step_s > 0)
    check(CVodeSetMaxStep(h.memory, options.max_step_s), "CVodeSetMaxStep");
  h.matrix = SUNDenseMatrix(size, size, h.context);
  h.solver = SUNLinSol_Dense(h.state, h.matrix, h.context);
  check(CVodeSetLinearSolver(h.memory, h.solver, h.matrix), "CVodeSetLinearSolver");
  std::vector<double> probe_state(size, 0.0), probe_matrix(size * size, 0.0);
  if (system.jacobian(0.0, probe_state.data(), probe_matrix.data()))
    check(CVodeSetJacFn(h.memory, jacobian_trampoline), "CVodeSetJacFn");
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(double time_s, const Eigen::VectorXd& state) {
  before_last_reset_ = statistics();
  ++before_last_reset_.reinitialisations;
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(handles_->state), state.size()) = state;
  check(CVodeReInit(handles_->memory, time_s, handles_->state), "CVodeReInit");
  time_s_ = time_s;
}

void CvodeIntegrator::advance_to(double time_s) {
  if (time_s <= time_s_) return;
  // Closer than CVODE can step ("tout too close to t0", when a breakpoint and a sample time
  // differ by rounding): the state would move by far less than any tolerance, so only the
  // clock advances.
  if (time_s - time_s_ < 1e-12 * std::max(1.0, std::abs(time_s))) {
    time_s_ = time_s;
    return;
  }
  check(CVodeSetStopTime(handles_->memory, time_s), "CVodeSetStopTime");
  realtype reached = time_s_;
  check(CVode(handles_->memory, time_s, handles_->state, &reached, CV_NORMAL), "CVode");
  time_s_ = time_s;
}

Eigen::Map<const Eigen::VectorXd> CvodeIntegrator::state() const {
  return {N_VGetArrayPointer(handles_->state), N_VGetLength(handles_->state)};
}

IntegratorStatistics CvodeIntegrator::statistics() const {
  long steps = 0, rhs = 0, jacobian_rhs = 0, jacobians = 0;
  CVodeGetNumSteps(handles_->memory, &steps);
  CVodeGetNumRhsEvals(handles_->memory, &rhs);
  CVodeGetNumLinRhsEvals(handles_->memory, &jacobian_rhs);
  CVodeGetNumJacEvals(handles_->memory, &jacobians);
  IntegratorStatistics stats = before_last_reset_;
  stats.steps += steps;
  stats.rhs_evaluations += rhs + jacobian_rhs;
  stats.jacobian_evaluations += jacobians;
  return stats;
}

}  // namespace handover
