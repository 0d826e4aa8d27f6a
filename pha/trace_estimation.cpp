#include "pha/trace_estimation.hpp"

#include <time.h>

#include <cmath>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"

namespace handover {
namespace {

Eigen::MatrixXd read_columns(const Trace& trace, const std::vector<std::string>& names,
                             const std::string& file) {
  Eigen::MatrixXd values(names.size(), trace.samples.size());
  for (size_t c = 0; c < names.size(); ++c) {
    const TraceColumn column(trace, names[c], file);
    for (size_t row = 0; row < trace.samples.size(); ++row) values(c, row) = column(trace, row);
  }
  return values;
}

}  // namespace

TraceColumn::TraceColumn(const Trace& trace, const std::string& name, const std::string& file) {
  const auto& standard = trace_standard_columns();
  for (size_t i = 1; i <= 12; ++i)
    if (standard[i] == name) standard_ = static_cast<int>(i);
  if (standard_ < 0) extra_ = trace.extra_column(name);
  if (standard_ < 0 && extra_ < 0)
    throw InputError(file, 1, name, "the model reads this column but the trace has none");
}

double TraceColumn::operator()(const Trace& trace, size_t row) const {
  if (extra_ >= 0) return trace.extra(row, extra_);
  const TraceSample& s = trace.samples[row];
  const int i = standard_ - 1;
  const Vec3& v = i < 3   ? s.position_m
                  : i < 6 ? s.velocity_m_per_s
                  : i < 9 ? s.setpoint1_m
                          : s.setpoint2_m;
  return v[i % 3];
}

EstimatorInputs bind_trace(const PhaModel& model, const Trace& trace, const std::string& file) {
  if (trace.samples.size() < 2)
    throw InputError(file, 0, "", "a trace needs at least two samples (one estimator step)");
  EstimatorInputs inputs;
  inputs.inputs = read_columns(trace, model.input_columns, file);
  inputs.observations = read_columns(trace, model.observation_columns, file);
  for (size_t row = 0; row < trace.samples.size(); ++row) {
    const TraceSample& s = trace.samples[row];
    inputs.times_s.push_back(s.time_s);
    int command = -1;
    if (s.command) {
      command = model.command_index(std::string(to_string(*s.command)));
      if (command < 0)
        throw InputError(
            file, static_cast<int>(row) + 2, "command",
            "command '" + std::string(to_string(*s.command)) + "' is not in the model");
    }
    inputs.commands.push_back(command);
    inputs.true_modes.push_back(s.mode ? model.mode_index(std::string(to_string(*s.mode))) : -1);
  }
  const double step = model.step_s;
  for (size_t row = 1; row < inputs.times_s.size(); ++row) {
    const double dt = inputs.times_s[row] - inputs.times_s[row - 1];
    if (std::abs(dt - step) > 1e-6 * step)
      throw InputError(file, static_cast<int>(row) + 2, "time",
                       "samples must be " + format_number(step) +
                           " s apart (the model's step); found a gap of " + format_number(dt) +
                           " s");
  }
  return inputs;
}

std::vector<EstimateRow> estimate_trace(HybridEstimator& estimator, const EstimatorInputs& in) {
  std::vector<EstimateRow> rows;
  rows.reserve(in.times_s.size());
  auto record = [&](size_t k) {
    const EstimateStep& e = estimator.estimate();
    rows.push_back({in.times_s[k], e.map_mode, e.mode_probabilities, e.state_mean, e.captured_mass,
                    e.recovered, e.model_fit, e.model_explains_data});
  };
  estimator.initialise(in.observations.col(0));
  record(0);
  Eigen::VectorXd held(in.inputs.rows());
  for (size_t k = 1; k < in.times_s.size(); ++k) {
    held = 0.5 * (in.inputs.col(k - 1) + in.inputs.col(k));
    estimator.step(in.commands[k - 1], held, in.observations.col(k));
    record(k);
  }
  return rows;
}

double time_steps(HybridEstimator& estimator, const EstimatorInputs& in) {
  auto thread_seconds = [] {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
  };
  estimator.initialise(in.observations.col(0));
  Eigen::VectorXd held(in.inputs.rows());
  const double start = thread_seconds();
  for (size_t k = 1; k < in.times_s.size(); ++k) {
    held = 0.5 * (in.inputs.col(k - 1) + in.inputs.col(k));
    estimator.step(in.commands[k - 1], held, in.observations.col(k));
  }
  return (thread_seconds() - start) / static_cast<double>(in.times_s.size() - 1);
}

void write_estimates(const PhaModel& model, const std::vector<EstimateRow>& rows,
                     const std::string& path) {
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  out << "time,map_mode";
  for (const std::string& mode : model.modes) out << ",p_" << mode;
  for (const std::string& state : model.state_names) out << ',' << state;
  out << ",captured_mass,recovered,model_fit,model_explains_data\n";
  for (const EstimateRow& row : rows) {
    out << format_number(row.time_s) << ',' << model.modes[row.map_mode];
    for (double p : row.mode_probabilities) out << ',' << format_number(p);
    for (double x : row.state_mean) out << ',' << format_number(x);
    out << ',' << format_number(row.captured_mass) << ','
        << (row.recovered == Recovery::none ? 0 : 1) << ',' << format_number(row.model_fit) << ','
        << (row.model_explains_data ? 1 : 0) << '\n';
  }
  file.commit();
}

}  // namespace handover
