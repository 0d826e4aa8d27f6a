#pragma once
// Simulated inputs for the estimator tests: whole seeded traces on the endpoint plant, or the
// part of one that holds WAM2-CLOSE and WAM1-OPEN (33.0 s to 37.5 s).
#include <string>

#include "pha/trace_estimation.hpp"
#include "plants/endpoint/endpoint_plant.hpp"

namespace handover {

inline Trace simulated_trace(const std::string& scenario, double mass_kg, uint64_t trial) {
  const std::string config_dir = HANDOVER_CONFIG_DIR;
  const TaskConfig tasks = TaskConfig::load(config_dir + "/task.yaml");
  const EndpointPlant plant(EndpointPlantConfig::load(config_dir + "/plant_endpoint.yaml"));
  return simulate(plant, tasks.task(scenario), {mass_kg, 11, trial}, 0.1);
}

inline EstimatorInputs handover_window(const PhaModel& model, const std::string& scenario,
                                       uint64_t trial) {
  Trace trace = simulated_trace(scenario, 1.175, trial);
  trace.samples =
      std::vector<TraceSample>(trace.samples.begin() + 330, trace.samples.begin() + 376);
  return bind_trace(model, trace, "window");
}

}  // namespace handover
