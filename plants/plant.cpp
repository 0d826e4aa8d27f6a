#include "plants/plant.hpp"

#include <cmath>
#include <stdexcept>

namespace handover {

std::unique_ptr<PlantState> Plant::start(const Task& task,
                                         const TrialConditions& conditions) const {
  if (!(conditions.object_mass_kg >= 0.0) || !std::isfinite(conditions.object_mass_kg))
    throw std::invalid_argument("object mass must be a finite number >= 0 kg");
  auto state = do_start(task, conditions);
  state->time_s = 0.0;
  state->scenario = task.scenario;
  return state;
}

PlantSample Plant::advance(PlantState& state, const Plan& plan, double time_s) const {
  if (!std::isfinite(time_s) || time_s <= state.time_s)
    throw std::invalid_argument(name() + " plant: advance to " + std::to_string(time_s) +
                                " s does not move forward from " + std::to_string(state.time_s));
  do_advance(state, plan, time_s);
  state.time_s = time_s;
  return do_sample(state, plan);
}

PlantSample Plant::sample(PlantState& state, const Plan& plan) const {
  return do_sample(state, plan);
}

Trace simulate(const Plant& plant, const Task& task, const TrialConditions& conditions,
               double sample_period_s) {
  if (!(sample_period_s > 0.0)) throw std::invalid_argument("sample period must be positive");
  Trace trace;
  trace.extra_columns = plant.extra_columns();
  auto state = plant.start(task, conditions);
  const long steps = std::lround(std::floor(task.plan.duration_s / sample_period_s + 1e-9));
  trace.samples.reserve(steps + 1);
  auto record = [&](PlantSample&& sample) {
    trace.samples.push_back(sample.sample);
    trace.extra_values.insert(trace.extra_values.end(), sample.extras.begin(), sample.extras.end());
  };
  record(plant.sample(*state, task.plan));
  // Times as k·Δt, never accumulated, so window membership is the same on every run.
  for (long k = 1; k <= steps; ++k) record(plant.advance(*state, task.plan, k * sample_period_s));
  return trace;
}

}  // namespace handover
