#pragma once
// The worst failing trial of a campaign, its fault parameters shrunk toward nominal while it
// still fails the same property, and the command that reproduces it.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "properties/handover_campaign.hpp"
#include "properties/kept_failures.hpp"

namespace handover {

struct Counterexample {
  uint64_t trial = 0;
  std::string property;
  std::string scenario;
  std::optional<double> robustness;  // at the start, when finite
  TrialParameters original;
  TrialParameters minimal;  // as original where shrinking was off or had nothing to move
  uint64_t evaluations = 0;
  std::string reproduce;  // a handover command line

  nlohmann::json to_json() const;
};

// `handover campaign <file> --trial <trial> --set name=value ...`: the trial with these parameters.
std::string reproduce_command(const CampaignConfig& config, uint64_t trial,
                              const TrialParameters& parameters);

// The worst of the kept failures (FailureRank: the lowest robustness; ties, as every boolean
// failure is −∞, to the trial nearest the nominal case, then to the lowest index), its
// parameters shrunk when `shrink`. Only failures of `property` count when it is given. None if
// no trial failed.
std::optional<Counterexample> worst_counterexample(const HandoverCampaign& campaign,
                                                   const KeptFailures& failures, bool shrink,
                                                   const std::string& property = "");

// "Worst counterexample: trial 60 (transfer) fails <property>[ with robustness r]; shrunk in
// 55 runs to: name=value ..." (or "not shrunk: ..."), then "Reproduce: <command>".
std::string describe(const Counterexample& counterexample);

}  // namespace handover
