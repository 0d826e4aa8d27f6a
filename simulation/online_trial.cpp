#include "simulation/online_trial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover {
namespace {

constexpr const char* kPhaseColumn = "executive_phase";
constexpr const char* kRecordedPrefix = "recorded_";

// The (position, velocity) state index pairs whose 2×2 covariance block is recorded: each state s
// whose velocity vs is a state too.
std::vector<std::pair<size_t, size_t>> covariance_blocks(const PhaModel& model) {
  const std::vector<std::string>& states = model.state_names;
  std::vector<std::pair<size_t, size_t>> blocks;
  for (size_t p = 0; p < states.size(); ++p) {
    const auto v = std::find(states.begin(), states.end(), "v" + states[p]);
    if (v != states.end()) blocks.emplace_back(p, static_cast<size_t>(v - states.begin()));
  }
  return blocks;
}

// Appends the estimator's per-step output as extra columns, named by online_trial_columns().
void add_estimate_columns(Trace& trace, const PhaModel& model, const std::vector<EstimateRow>& rows,
                          const std::vector<Eigen::MatrixXd>& covariances,
                          const std::vector<double>& phases) {
  const std::vector<std::string> names = online_trial_columns(model);
  auto name = names.begin();
  auto add = [&](auto value_of) {
    std::vector<double> values;
    for (const EstimateRow& row : rows) values.push_back(value_of(row));
    trace.add_extra_column(*name++, values);
  };
  add([](const EstimateRow& r) { return double(r.map_mode); });
  for (int m = 0; m < model.mode_count(); ++m)
    add([m](const EstimateRow& r) { return r.mode_probabilities[m]; });
  for (int i = 0; i < model.state_size(); ++i)
    add([i](const EstimateRow& r) { return r.state_mean[i]; });
  add([](const EstimateRow& r) { return r.captured_mass; });
  add([](const EstimateRow& r) { return r.model_fit; });
  add([](const EstimateRow& r) { return r.model_explains_data ? 1.0 : 0.0; });
  auto add_entry = [&](size_t i, size_t j) {
    std::vector<double> values;
    for (const Eigen::MatrixXd& covariance : covariances) values.push_back(covariance(i, j));
    trace.add_extra_column(*name++, values);
  };
  for (const auto& [p, v] : covariance_blocks(model))
    add_entry(p, p), add_entry(p, v), add_entry(v, v);
  trace.add_extra_column(*name, phases);
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The plan as a plant whose hands act `delay_s` late carries it out.
void delay_commands(const Plan& believed, double delay_s, Plan& acted) {
  acted = believed;
  for (CommandWindow& window : acted.commands) window.start_s += delay_s;
}

}  // namespace

PlantColumns plant_columns_for_trial(const std::vector<std::string>& plant_columns,
                                     const std::vector<std::string>& trial_columns) {
  PlantColumns out;
  for (size_t c = 0; c < plant_columns.size(); ++c) {
    const std::string& name = plant_columns[c];
    if (contains(trial_columns, name)) {
      out.names.push_back(kRecordedPrefix + name);
      out.kept.push_back(c);
      out.renamed.push_back(name);
    } else if (name.starts_with(kRecordedPrefix) &&
               contains(trial_columns, name.substr(std::string_view(kRecordedPrefix).size())) &&
               contains(plant_columns, name.substr(std::string_view(kRecordedPrefix).size()))) {
      out.dropped.push_back(name);  // superseded by the newer estimate renamed into its place
    } else {
      out.names.push_back(name);
      out.kept.push_back(c);
    }
  }
  return out;
}

std::vector<std::string> online_trial_columns(const PhaModel& model) {
  std::vector<std::string> names = {"map_mode_index"};
  for (const std::string& mode : model.modes) names.push_back("p_" + mode);
  for (const std::string& state : model.state_names) names.push_back("est_" + state);
  names.push_back("captured_mass");
  names.push_back("model_fit");
  names.push_back("model_explains_data");
  const std::vector<std::string>& states = model.state_names;
  for (const auto& [p, v] : covariance_blocks(model))
    for (const auto& [i, j] : {std::pair{p, p}, std::pair{p, v}, std::pair{v, v}})
      names.push_back("cov_" + states[i] + "_" + states[j]);
  names.push_back(kPhaseColumn);
  return names;
}

std::string_view to_string(TaskOutcome outcome) {
  switch (outcome) {
    case TaskOutcome::delivered:
      return "delivered";
    case TaskOutcome::aborted_safely:
      return "aborted-safely";
    case TaskOutcome::dropped:
      return "dropped";
    case TaskOutcome::unsafe:
      return "unsafe";
  }
  return "unknown";
}

OnlineTrial run_online_trial(const Plant& plant, double period, const Task& scripted,
                             const DiscreteModel& discrete, const TrialConditions& conditions,
                             const OnlineTrialOptions& options) {
  const PhaModel& model = discrete.model;
  if (std::abs(period - model.step_s) > 1e-9 * model.step_s)
    throw std::invalid_argument("the plant samples every " + std::to_string(period) +
                                " s but the estimator steps every " + std::to_string(model.step_s) +
                                " s");
  if (model.modes != std::vector<std::string>{"empty", "WAM2", "both"})
    throw std::invalid_argument("the task executive needs a model with modes [empty, WAM2, both]");
  Plan plan = scripted.plan;  // the executive's to change; the scenario stays the plant's
  TaskExecutive executive(scripted.plan, period);
  auto estimator = make_estimator(options.estimator, discrete, options.estimator_options);
  const bool delayed = options.command_delay_s > 0.0;
  Plan acted;  // what the plant carries out when its commands are delayed
  if (delayed) delay_commands(plan, options.command_delay_s, acted);
  const Plan& plant_plan = delayed ? acted : plan;
  auto state = plant.start({plant_plan, scripted.scenario}, conditions);

  OnlineTrial trial;
  Trace& trace = trial.trace;
  const PlantColumns columns =
      plant_columns_for_trial(plant.extra_columns(), online_trial_columns(model));
  trace.extra_columns = columns.names;
  trial.renamed_plant_columns = columns.renamed;
  trial.dropped_plant_columns = columns.dropped;
  std::vector<double> phases;
  std::vector<Eigen::MatrixXd> covariances;
  const SensorFaults& faults = options.sensor_faults;
  auto record = [&](PlantSample&& sample) {
    TraceSample& s = sample.sample;
    const double t = s.time_s;
    if (!trace.samples.empty() && t >= faults.dropout_start_s &&
        t < faults.dropout_start_s + faults.dropout_duration_s) {
      s.position_m = trace.samples.back().position_m;
      s.velocity_m_per_s = trace.samples.back().velocity_m_per_s;
    }
    if (faults.glitch_magnitude_m != 0.0 && std::abs(t - faults.glitch_time_s) < 0.5 * period)
      s.position_m.z() -= faults.glitch_magnitude_m;
    if (delayed) s.command = plan.command_at(t);
    trace.samples.push_back(s);
    for (size_t c : columns.kept) trace.extra_values.push_back(sample.extras[c]);
    if (options.on_sample) options.on_sample(*state);
  };
  auto after_estimate = [&](double time_s) {
    const EstimateStep& e = estimator->estimate();
    trial.estimates.push_back({time_s, e.map_mode, e.mode_probabilities, e.state_mean,
                               e.captured_mass, e.recovered, e.model_fit, e.model_explains_data});
    covariances.push_back(e.state_covariance);
    executive.update(time_s, e, plan);
    if (delayed) delay_commands(plan, options.command_delay_s, acted);  // the plan may have changed
    phases.push_back(static_cast<double>(executive.phase()));
  };
  // Columns are resolved once on the first sample, then read at each new row.
  record(plant.sample(*state, plant_plan));
  std::vector<TraceColumn> inputs, observations;
  for (const std::string& name : model.input_columns)
    inputs.emplace_back(trace, name, "the plant's trace");
  for (const std::string& name : model.observation_columns)
    observations.emplace_back(trace, name, "the plant's trace");
  Eigen::VectorXd y(observations.size()), u_before(inputs.size()), u_now(inputs.size());
  auto read = [&](const std::vector<TraceColumn>& columns, size_t row, Eigen::VectorXd& out) {
    for (size_t i = 0; i < columns.size(); ++i) out[i] = columns[i](trace, row);
  };
  read(observations, 0, y);
  estimator->initialise(y);
  after_estimate(0.0);

  const long steps = std::lround(std::floor(plan.duration_s / period + 1e-9));
  for (long k = 1; k <= steps; ++k) {
    record(plant.advance(*state, plant_plan, k * period));
    const TraceSample& previous = trace.samples[k - 1];
    const int command =
        previous.command ? model.command_index(std::string(to_string(*previous.command))) : -1;
    read(inputs, k - 1, u_before);
    read(inputs, k, u_now);
    read(observations, k, y);
    estimator->step(command, 0.5 * (u_before + u_now), y);
    after_estimate(trace.samples[k].time_s);
  }
  add_estimate_columns(trace, model, trial.estimates, covariances, phases);
  if (trace.has_true_mode()) trial.outcome = classify_outcome(trace);
  trial.decided_at_s = executive.decided_at_s();
  trial.decision_reason = executive.decision_reason();
  trial.aborted_unexplained = executive.aborted_unexplained();
  return trial;
}

TaskOutcome classify_outcome(const Trace& trace) {
  const int phase_column = trace.extra_column(kPhaseColumn);
  if (phase_column < 0 || !trace.has_true_mode())
    throw std::invalid_argument(
        "classifying an outcome needs true modes and the executive's phase");
  auto phase = [&](size_t row) {
    return static_cast<ExecutivePhase>(std::lround(trace.extra(row, phase_column)));
  };
  // Dropped: in neither hand. WAM2 empty with WAM1 still holding the object (a contact plant's
  // pull-away can draw it out of WAM2's hand when WAM1 did not let go) is not a drop.
  const int wam1_column = trace.extra_column(kWam1HoldsColumn);
  auto dropped_or_safe = [&](size_t row) {
    const bool wam1_holds = wam1_column >= 0 && trace.extra(row, wam1_column) > 0.5;
    return *trace.samples[row].mode == GraspMode::empty && !wam1_holds
               ? TaskOutcome::dropped
               : TaskOutcome::aborted_safely;
  };
  for (size_t row = 0; row < trace.samples.size(); ++row) {
    const ExecutivePhase p = phase(row);
    if (p == ExecutivePhase::scripted || p == ExecutivePhase::waiting) continue;
    const GraspMode mode = *trace.samples[row].mode;
    if (p == ExecutivePhase::aborting) return dropped_or_safe(row);
    if (p == ExecutivePhase::retreating) {
      if (mode == GraspMode::both) return TaskOutcome::unsafe;  // backing away from WAM1's grip
      return dropped_or_safe(row);
    }
    // Delivering: WAM2 must hold the object alone from here until its WAM2-OPEN.
    if (mode != GraspMode::WAM2) return TaskOutcome::unsafe;
    for (size_t later = row; later < trace.samples.size(); ++later) {
      const TraceSample& s = trace.samples[later];
      if (s.command == HandCommand::WAM2_OPEN) return TaskOutcome::delivered;
      if (s.mode != GraspMode::WAM2) return TaskOutcome::dropped;
    }
    return TaskOutcome::dropped;  // never released at the drop-off within the run
  }
  return TaskOutcome::aborted_safely;  // no decision within the run: nobody moved
}

}  // namespace handover
