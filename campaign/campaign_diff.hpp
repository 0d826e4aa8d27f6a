#pragma once
// Two campaigns compared, as a regression gate: each property's success probability in A and B
// (the difference with Newcombe's interval; a regression when Fisher's exact test says B is
// worse), and means of per-trial quantities where larger is worse (Welch). The family of
// comparisons is corrected by Holm's procedure, so two runs that differ only in their seed
// flag a regression with probability at most 1 − confidence, however many properties there are.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/statistics.hpp"

namespace handover {

enum class Change { none, regression, improvement };
const char* to_string(Change change);

struct ProportionChange {
  std::string property;
  uint64_t successes_a = 0, trials_a = 0, successes_b = 0, trials_b = 0;
  ProbabilityInterval difference;        // of p_b − p_a, at the campaign's confidence
  double p_worse = 1.0, p_better = 1.0;  // one-sided Fisher exact p-values
  bool gated = true;                     // false for outcome.* indicators: shown, never flagged
  Change change = Change::none;
};

// A per-trial quantity where larger is worse (a Fig. 14 cell's MAP error, say).
struct MeanSamples {
  std::string name;
  std::vector<double> a, b;
};

struct MeanChange {
  std::string name;
  size_t trials_a = 0, trials_b = 0;
  double mean_a = 0.0, mean_b = 0.0;
  WelchComparison welch;  // of mean_b − mean_a
  double p_better = 1.0;
  Change change = Change::none;
};

struct CampaignDiff {
  double confidence = 0.95;
  std::vector<ProportionChange> properties;  // those both campaigns report, by name
  std::vector<MeanChange> means;
  std::vector<std::string> only_in_a, only_in_b;

  bool regressed() const;
  std::string table() const;
  nlohmann::json to_json() const;
};

// From two summary.json contents (CampaignSummary::to_json) and the means to compare; throws
// std::invalid_argument when a summary is not one.
CampaignDiff diff_campaigns(const nlohmann::json& summary_a, const nlohmann::json& summary_b,
                            const std::vector<MeanSamples>& means, double confidence);

}  // namespace handover
