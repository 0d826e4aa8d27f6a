#pragma once
// Fig. 14 of the paper: the percentage of 0.1 s steps at which the MAP mode differs from the
// true mode, per scenario and object mass, as a report over a campaign's trial log (the trials
// are properties/fig14_campaign.hpp's).
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/requirement.hpp"
#include "campaign/statistics.hpp"
#include "campaign/trial_log.hpp"
#include "pha/estimator.hpp"

namespace handover {

struct Fig14Options {
  std::vector<std::string> scenarios = {"transfer", "missed", "stuck", "slipped"};
  std::vector<double> masses_kg = {0.550, 1.175, 2.050};
  int trials = 20;  // per cell (scenario, mass)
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

// The table from a Fig. 14 campaign's trial records (any order): cells in the order of
// `options` (scenarios × masses), each cell's trials in index order, the mean and its Student-t
// interval at options.confidence, clipped at 0. `variant`: the comparison variant whose numbers
// to take (details.variants[v]); none for a campaign of one estimator. Throws
// std::invalid_argument when a cell lacks trials or a record belongs to another cell.
Fig14Summary fig14_from_records(const std::vector<TrialRecord>& records,
                                const Fig14Options& options,
                                std::optional<size_t> variant = std::nullopt);

// The requirements of a Fig. 14 campaign file's `requirements` mapping (in `root`) on the mean
// MAP error in % of steps: `map_error_percent: {at_most: 5}` in every cell,
// `<scenario>.map_error_percent: {at_most: 5}` in each cell of one scenario of `scenarios`;
// thresholds in [0, 100]. Errors name the file, line and field.
std::vector<Requirement> read_fig14_requirements(const ConfigMap& root,
                                                 const std::vector<std::string>& scenarios);

// Each requirement judged in each cell it covers, on the cell's interval as the table shows it
// (judge_mean_requirement over its trials, cut to [0, 100] %): in the requirements' order, then
// the cells', each named by its cell ("map_error_percent[stuck, 2.05 kg]").
std::vector<RequirementResult> judge_fig14_requirements(
    const std::vector<Requirement>& requirements, const Fig14Summary& summary, double confidence);

// How a Fig. 14 mean's interval is named wherever one is printed: "95 % Student-t interval of
// the mean, cut to [0, 100] %", with a warning when a cell has fewer than 10 trials.
std::string map_error_interval_wording(double confidence, bool under_ten_trials);

// The Fig. 14 quantity of any campaign whose trials record details.scenario and
// details.map_error_percent (the hand-over campaign), per scenario, over trials fed one at a
// time (errored ones skipped; in index order, for sums that do not depend on timing): the mean
// and its Student-t interval, cut to [0, 100] %, as printed after the campaign table.
struct ScenarioMapError {
  std::string scenario;
  uint64_t trials = 0;
  double mean = 0.0;
  std::optional<MeanInterval> interval;  // cut to [0, 100] %; none under two trials
};

class MapErrorByScenario {
 public:
  void add(const TrialRecord& record);
  std::string report(double confidence) const;
  std::vector<ScenarioMapError> scenarios(double confidence) const;  // by scenario name

 private:
  std::map<std::string, RunningMean> errors_;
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

// Markdown: one table per scenario, a row per variant with the MAP error and mean detection
// delay per mass, and the variant's microseconds per step.
std::string comparison_table(const std::vector<EstimatorVariant>& variants,
                             const std::vector<Fig14Summary>& summaries);

}  // namespace handover
