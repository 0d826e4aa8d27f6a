#pragma once
// Statistical requirements on a campaign's properties, "P(property holds) ≥ at_least" (or
// "≤ at_most", for the rate of a failure indicator), each judged from the property's
// Clopper-Pearson interval at the campaign's confidence; or on a mean (Fig. 14's MAP error,
// "≤ at_most" percent), judged from its Student-t interval.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/statistics.hpp"
#include "core/config.hpp"

namespace handover {

struct Requirement {
  enum class Bound { at_least, at_most };
  std::string property;
  double threshold = 0.0;  // a probability in [0, 1], or a bound on a mean
  Bound bound = Bound::at_least;
  const char* key() const { return bound == Bound::at_least ? "at_least" : "at_most"; }
};

enum class RequirementVerdict {
  met,        // the interval lies on the threshold's required side (at_least: its lower bound
              // is at least the threshold; at_most: its upper bound at most)
  violated,   // it lies wholly on the other side
  undecided,  // the interval holds the threshold, or no trial reported the property
};

// "met", "violated" or "undecided", as written to summaries.
const char* to_string(RequirementVerdict verdict);

struct RequirementResult {
  Requirement requirement;
  bool of_mean = false;    // judge_mean_requirement's: a mean and its interval, not a probability
  uint64_t successes = 0;  // of a probability
  uint64_t trials = 0;     // trials that reported the property (0: none did)
  double estimate = 0.0;   // NaN when no trial reported the property
  ProbabilityInterval interval;
  RequirementVerdict verdict = RequirementVerdict::undecided;
  // 0 once decided. Undecided: the further campaign trials that would likely decide it were the
  // rate to stay at the estimate (clopper_pearson_trials_to_decide) and the same share of trials
  // to report the property (a quarter, say, for one scenario of four); none when more trials at
  // this rate cannot decide it (the estimate equals the threshold) or no trial reported it.
  // Of a mean: the further values it averages (student_t_trials_to_decide).
  std::optional<uint64_t> trials_to_decide;

  // "task.safe >= 0.99", "outcome.unsafe <= 0.01".
  std::string name() const;
  // One line: the verdict and why, e.g. "undecided: the 95% interval [0.9227, 0.9826] holds
  // 0.95; about 1151 more trials would decide it at this rate".
  std::string explanation(double confidence) const;
  // property, at_least or at_most, estimate, interval, verdict, trials_to_decide (null: none).
  nlohmann::json to_json() const;
};

// Violated if any requirement is, else undecided if any is, else met (also for none).
RequirementVerdict overall_verdict(const std::vector<RequirementResult>& results);

// The verdicts as a table (requirement, estimate, interval, verdict), then how many have each
// verdict and what they mean, as the campaign's report prints them.
std::string requirements_table(const std::vector<RequirementResult>& results, double confidence);

// The `requirements` mapping of a campaign file's `parent` map, in file order: each key names
// what is required (a property), each value is {at_least: x} or {at_most: x} with x in `range`.
// Errors name the file, line and field; an empty mapping is one.
std::vector<Requirement> read_requirements(const ConfigMap& parent, Range range);

// `successes` of the `trials` that reported the property, out of the campaign's
// `campaign_trials`. Throws std::invalid_argument for a threshold outside [0, 1] (or NaN) or
// successes > trials > campaign_trials.
RequirementResult judge_requirement(const Requirement& requirement, uint64_t successes,
                                    uint64_t trials, uint64_t campaign_trials, double confidence);

// A requirement on the mean of `values` (at least two), from their Student-t interval at
// `confidence` cut to the quantity's support [low, high] (a percentage: [0, 100]). Throws
// std::invalid_argument for a threshold outside the support (or NaN).
RequirementResult judge_mean_requirement(const Requirement& requirement,
                                         const std::vector<double>& values, double confidence,
                                         double low, double high);

}  // namespace handover
