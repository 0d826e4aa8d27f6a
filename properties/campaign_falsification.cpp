#include "properties/campaign_falsification.hpp"

#include <cmath>
#include <stdexcept>

#include "campaign/trial_executor.hpp"
#include "properties/counterexample.hpp"

namespace handover {

nlohmann::json CampaignFalsification::to_json() const {
  return {{"property", property},
          {"optimiser", to_string(optimiser)},
          {"seed", seed},
          {"trial", trial},
          {"robustness",
           std::isfinite(robustness) ? nlohmann::json(robustness) : nlohmann::json(nullptr)},
          {"falsified", robustness < 0.0},
          {"parameters", parameters},
          {"varied", varied},
          {"evaluations", evaluations},
          {"first_failure", first_failure ? nlohmann::json(*first_failure) : nlohmann::json()},
          {"reproduce", reproduce}};
}

double checked_robustness(const TrialOutcome& outcome, const std::string& property) {
  if (const std::optional<double> r = property_robustness(outcome, property)) return *r;
  std::string known;
  for (const auto& [name, holds] : outcome.verdicts) known += (known.empty() ? "" : ", ") + name;
  throw std::invalid_argument("the campaign checks no property '" + property + "'; it checks " +
                              known);
}

CampaignFalsification falsify(const HandoverCampaign& campaign, const std::string& property,
                              uint64_t trial, const FalsificationOptions& options, int threads) {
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
  // Point i of the batch under way runs as the executor's trial i.
  const std::vector<std::vector<double>>* batch = nullptr;
  ThreadTrialExecutor executor(
      threads, [&](uint64_t i) { return campaign.run(trial, with((*batch)[i])).outcome; });
  auto robustness = [&](const std::vector<std::vector<double>>& points) {
    batch = &points;
    std::vector<double> values;
    for (const TrialOutcome& outcome : run_trials_in_order(executor, points.size()))
      values.push_back(checked_robustness(outcome, property));
    return values;
  };
  const FalsificationSummary summary = minimise_batch_robustness(box, robustness, options);
  CampaignFalsification result;
  result.property = property;
  result.optimiser = options.optimiser;
  result.seed = options.seed;
  result.trial = trial;
  result.parameters = with(summary.best);
  result.robustness = summary.robustness;
  result.evaluations = summary.evaluations;
  result.first_failure = summary.first_failure;
  for (const FalsificationBound& b : box) result.varied.push_back(b.name);
  result.reproduce = reproduce_command(campaign.config(), trial, result.parameters);
  return result;
}

}  // namespace handover
