#pragma once
// Running an estimator over a recorded trace: the model names the trace columns it reads
// (inputs, observations), the trace's hand commands and true modes are matched by name.
#include <string>
#include <vector>

#include "core/trace.hpp"
#include "pha/estimator.hpp"

namespace handover {

// A named trace column (a standard one or an extra), resolved once, read at any row; throws
// InputError naming the file and column when the trace has no such column.
class TraceColumn {
 public:
  TraceColumn(const Trace& trace, const std::string& name, const std::string& file);
  double operator()(const Trace& trace, size_t row) const;

 private:
  int standard_ = -1;
  int extra_ = -1;
};

struct EstimatorInputs {
  std::vector<double> times_s;
  std::vector<int> commands;     // model command index per sample, −1 for none
  Eigen::MatrixXd inputs;        // m × samples
  Eigen::MatrixXd observations;  // p × samples
  std::vector<int> true_modes;   // model mode index per sample, −1 where unknown
};

// Reads what the model needs from the trace; throws InputError naming the trace file and the
// missing column, command or mode.
EstimatorInputs bind_trace(const PhaModel& model, const Trace& trace,
                           const std::string& trace_file);

struct EstimateRow {
  double time_s = 0.0;
  int map_mode = 0;
  Eigen::VectorXd mode_probabilities;
  Eigen::VectorXd state_mean;
  double captured_mass = 1.0;
  Recovery recovered = Recovery::none;
  double model_fit = 0.0;  // EstimateStep::model_fit
  bool model_explains_data = true;
};

// Initialises on the first sample, then steps once per later sample, the command of the step's
// first sample and the mean of its two inputs held over the step.
std::vector<EstimateRow> estimate_trace(HybridEstimator& estimator, const EstimatorInputs& inputs);

// The same steps, recording nothing: this thread's CPU seconds per step (immune to other
// processes sharing the core, unlike a wall clock).
double time_steps(HybridEstimator& estimator, const EstimatorInputs& inputs);

// est.csv: time,map_mode,p_<mode>...,<state names>...,captured_mass,recovered,model_fit,
// model_explains_data (written atomically); recovered is 1 where the step re-initialised from its
// observation, else 0; model_fit the best hypothesis's windowed NIS, model_explains_data 1 where
// it is within the model's bound (PhaModel::validity), else 0.
void write_estimates(const PhaModel& model, const std::vector<EstimateRow>& rows,
                     const std::string& path);

}  // namespace handover
