#pragma once
// Fig. 14 of the paper: the percentage of 0.1 s steps at which the MAP mode differs from the
// true mode, per scenario and object mass, over many seeded trials on a plant.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/task.hpp"
#include "pha/model.hpp"
#include "plants/plant.hpp"

namespace handover {

struct Fig14Options {
  std::vector<std::string> scenarios = {"transfer", "missed", "stuck", "slipped"};
  std::vector<double> masses_kg = {0.550, 1.175, 2.050};
  int trials = 20;
  uint64_t seed = 1;
  std::string estimator = "kbest";
  int k = 20;
  double confidence = 0.95;
  int threads = 0;  // 0: all cores
};

struct Fig14Cell {
  std::string scenario;
  double mass_kg = 0.0;
  std::vector<double> error_percent;          // per trial, in trial order
  std::vector<double> mean_detection_delay_s; // per trial, mean over its detected transitions
  int undetected_transitions = 0;
  double mean_error_percent = 0.0;
  double interval_low = 0.0, interval_high = 0.0;  // confidence interval of the mean
};

struct Fig14Summary {
  std::vector<Fig14Cell> cells;
  double wall_time_s = 0.0;
  std::string table() const;  // scenarios as rows, masses as columns
  nlohmann::json to_json(const Fig14Options& options) const;
};

// Trial i of cell (scenario, mass) runs on streams (seed ⊕ hash(scenario, mass), i): the same
// numbers for any thread count and whichever other cells run.
Fig14Summary run_fig14(const Plant& plant, double sample_period_s, const TaskConfig& tasks,
                       const std::string& model_path, const Fig14Options& options);

}  // namespace handover
