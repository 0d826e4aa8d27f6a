#include "properties/campaign_falsification.hpp"

#include <cmath>
#include <stdexcept>

#include "properties/counterexample.hpp"

namespace handover {

nlohmann::json CampaignFalsification::to_json() const {
  return {{"property", property},
          {"trial", trial},
          {"robustness",
           std::isfinite(robustness) ? nlohmann::json(robustness) : nlohmann::json(nullptr)},
          {"falsified", robustness < 0.0},
          {"parameters", parameters},
          {"varied", varied},
          {"evaluations", evaluations},
          {"reproduce", reproduce}};
}

CampaignFalsification falsify(const HandoverCampaign& campaign, const std::string& property,
                              uint64_t trial, const FalsificationOptions& options) {
  const TrialParameters drawn = campaign.draw_parameters(trial);
  std::vector<FalsificationBound> box;
  for (const auto& [name, distribution] : campaign.config().parameters)
    if (std::isfinite(distribution.lower()) && std::isfinite(distribution.upper()) &&
        distribution.lower() < distribution.upper())
      box.push_back({name, distribution.lower(), distribution.upper()});
  if (box.empty())
    throw std::invalid_argument("the campaign draws no parameter over a range to search");
  auto with = [&](const std::vector<double>& values) {
    TrialParameters p = drawn;
    for (size_t i = 0; i < box.size(); ++i) p[box[i].name] = values[i];
    return p;
  };
  auto robustness = [&](const std::vector<double>& values) {
    const TrialOutcome outcome = campaign.run(trial, with(values)).outcome;
    if (const std::optional<double> r = property_robustness(outcome, property)) return *r;
    std::string known;
    for (const auto& [name, holds] : outcome.verdicts) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("the campaign checks no property '" + property + "'; it checks " +
                                known);
  };
  const FalsificationSummary summary = minimise_robustness(box, robustness, options);
  CampaignFalsification result;
  result.property = property;
  result.trial = trial;
  result.parameters = with(summary.best);
  result.robustness = summary.robustness;
  result.evaluations = summary.evaluations;
  for (const FalsificationBound& b : box) result.varied.push_back(b.name);
  result.reproduce = reproduce_command(campaign.config(), trial, result.parameters);
  return result;
}

}  // namespace handover
