#pragma once
// Which failing trials of a campaign are worth keeping, chosen without holding every trial: the
// worst few of each property (the worst counterexample and the JUnit cases come from them) and
// the first few failing trials. The choice depends only on the trials seen, not on the order
// they are seen in, so while trials run it also says which traces must be written.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "campaign/trial_log.hpp"
#include "properties/campaign_config.hpp"

namespace handover {

// How bad one failure of a property is, for ranking, least first: the lower robustness (a
// boolean failure, without a finite margin, is −∞), then nearer the nominal case (the sum over
// the parameters with a nominal value of |value − nominal| over their range's width), then the
// lower trial index.
struct FailureRank {
  double robustness = 0.0;
  double distance_from_nominal = 0.0;
  uint64_t trial = 0;
  auto operator<=>(const FailureRank&) const = default;
};

// The requirement failures of one hand-over trial (outcome.* indicators are not failures), each
// with its rank, read from the outcome's details (robustness, parameters).
std::vector<std::pair<std::string, FailureRank>> rank_failures(const CampaignConfig& config,
                                                               uint64_t trial,
                                                               const TrialOutcome& outcome);

class KeptFailures {
 public:
  struct Failure {
    FailureRank rank;
    std::string scenario;
  };

  KeptFailures(const CampaignConfig& config, KeptFailureCounts counts);

  // Takes one finished trial (errored ones have no verdicts and are skipped); returns whether
  // it is among the kept ones now.
  bool add(uint64_t trial, const TrialOutcome& outcome);

  // The worst failures of each failed property, worst first: worst_per_property of them, or the
  // worst one alone when that is 0 (its trace is then not kept).
  const std::map<std::string, std::vector<Failure>>& worst() const { return worst_; }
  // The worst failure of `property`, or of any property when it is empty.
  std::optional<std::pair<std::string, Failure>> worst_of(const std::string& property = "") const;
  // Every kept trial: each property's worst and the first failing ones.
  std::set<uint64_t> trials() const;
  uint64_t failing_trials() const { return failing_trials_; }

 private:
  const CampaignConfig& config_;
  KeptFailureCounts counts_;
  std::map<std::string, std::vector<Failure>> worst_;
  std::set<uint64_t> first_;
  uint64_t failing_trials_ = 0;
};

}  // namespace handover
