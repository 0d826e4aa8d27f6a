#pragma once
// Falsifying one property of a hand-over campaign: trial `trial`'s streams (noise, timing, the
// plant's per-trial draws) stay fixed while the campaign's parameters move inside the ranges
// of their distributions, toward the lowest robustness of the property.
#include <nlohmann/json.hpp>
#include <string>

#include "campaign/falsification.hpp"
#include "properties/handover_campaign.hpp"

namespace handover {

struct CampaignFalsification {
  std::string property;
  uint64_t trial = 0;
  TrialParameters parameters;  // where the robustness was lowest
  double robustness = 0.0;     // −inf: the property failed without a finite margin
  uint64_t evaluations = 0;
  std::vector<std::string> varied;  // the parameters searched over (the others as drawn)
  std::string reproduce;

  nlohmann::json to_json() const;
};

// Throws std::invalid_argument when the campaign checks no such property or draws no parameter
// over a range. A property that holds has robustness +inf where it has no finite margin.
CampaignFalsification falsify(const HandoverCampaign& campaign, const std::string& property,
                              uint64_t trial, const FalsificationOptions& options);

}  // namespace handover
