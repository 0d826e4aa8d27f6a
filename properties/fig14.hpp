#pragma once
// Fig. 14 of the paper: the percentage of 0.1 s steps at which the MAP mode differs from the
// true mode, per scenario and object mass, over many seeded trials on a plant.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/task.hpp"
#include "pha/estimator.hpp"
#include "plants/plant.hpp"

namespace handover {

struct Fig14Options {
  std::vector<std::string> scenarios = {"transfer", "missed", "stuck", "slipped"};
  std::vector<double> masses_kg = {0.550, 1.175, 2.050};
  int trials = 20;
  uint64_t seed = 1;
  std::string estimator = "kbest";
  EstimatorOptions estimator_options;  // k, merge history, fast path
  double confidence = 0.95;
  int threads = 0;  // 0: all cores
};

struct Fig14Cell {
  std::string scenario;
  double mass_kg = 0.0;
  std::vector<double> error_percent;           // per trial, in trial order
  std::vector<double> mean_detection_delay_s;  // per trial, mean over its detected transitions
  int undetected_transitions = 0;
  double estimator_seconds = 0.0;  // thread CPU time in estimator steps (comparisons only)
  long estimator_steps = 0;
  double mean_error_percent = 0.0;
  double interval_low = 0.0, interval_high = 0.0;  // confidence interval of the mean
};

struct Fig14Summary {
  std::vector<Fig14Cell> cells;
  double wall_time_s = 0.0;
  std::string table() const;             // scenarios as rows, masses as columns
  double microseconds_per_step() const;  // thread CPU time per estimator step, over all cells
  nlohmann::json to_json(const Fig14Options& options) const;
};

// One estimator configuration of an accuracy-versus-cost comparison.
struct EstimatorVariant {
  std::string label;  // e.g. "kbest k=20"
  std::string estimator;
  EstimatorOptions options;
};

// The comparison's estimators: kbest with k = 1, 5, 20, 100, kbest-merge (k and history from
// `base`), imm, gpb2; the fast path as in `base`.
std::vector<EstimatorVariant> comparison_variants(const EstimatorOptions& base);

// Trial i of cell (scenario, mass) runs on streams (seed ⊕ hash(scenario, mass), i): the same
// numbers for any thread count and whichever other cells run.
Fig14Summary run_fig14(const Plant& plant, double sample_period_s, const TaskConfig& tasks,
                       const std::string& model_path, const Fig14Options& options);

// The same trials (simulated once each) for every variant; options.estimator and
// options.estimator_options are ignored. Each trial's estimators run one after another on one
// thread; each is replayed once more, recording nothing, for its thread CPU time per step.
std::vector<Fig14Summary> run_fig14_variants(const Plant& plant, double sample_period_s,
                                             const TaskConfig& tasks, const std::string& model_path,
                                             const Fig14Options& options,
                                             const std::vector<EstimatorVariant>& variants);

// Markdown: one table per scenario, a row per variant with the MAP error and mean detection
// delay per mass, and the variant's microseconds per step.
std::string comparison_table(const std::vector<EstimatorVariant>& variants,
                             const std::vector<Fig14Summary>& summaries);

}  // namespace handover
