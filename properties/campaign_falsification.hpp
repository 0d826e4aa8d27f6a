#pragma once
// Falsifying one property of a hand-over campaign: trial `trial`'s streams (noise, timing, the
// plant's per-trial draws) stay fixed while the campaign's parameters move inside the ranges
// of their distributions, toward the lowest robustness of the property.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "campaign/falsification.hpp"
#include "properties/handover_campaign.hpp"

namespace handover {

struct CampaignFalsification {
  std::string property;
  Optimiser optimiser = Optimiser::compass;
  uint64_t seed = 0;  // the search's
  uint64_t trial = 0;
  TrialParameters parameters;  // where the robustness was lowest
  double robustness = 0.0;     // −inf: the property failed without a finite margin
  uint64_t evaluations = 0;
  std::optional<uint64_t> first_failure;  // simulations up to the first failure found
  std::vector<std::string> varied;        // the parameters searched over (the others as drawn)
  std::string reproduce;

  nlohmann::json to_json() const;
};

// Throws std::invalid_argument when the campaign checks no such property or draws no parameter
// over a range. A property that holds has robustness +inf where it has no finite margin. The
// points of a batch (a pagmo population, uniform draws) run as trials on `threads` threads
// (0: all cores).
CampaignFalsification falsify(const HandoverCampaign& campaign, const std::string& property,
                              uint64_t trial, const FalsificationOptions& options, int threads = 1);

// property_robustness (handover_campaign.hpp), or std::invalid_argument naming the properties the
// trial checked when it gave no verdict for this one.
double checked_robustness(const TrialOutcome& outcome, const std::string& property);

}  // namespace handover
