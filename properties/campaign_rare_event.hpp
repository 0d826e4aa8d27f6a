#pragma once
// The probability that a property of a hand-over campaign fails, estimated by cross-entropy
// importance sampling (campaign/rare_event.hpp) when it is too rare for plain Monte Carlo.
//
// The steered inputs are the campaign's own random choices, each a standard normal variate: the
// scenario (when the campaign has several), and for every parameter its draw and, for one with
// a `probability:`, its gate. Through Distribution::value_at they have exactly the campaign's
// distributions, so the estimand is the campaign's: the probability that a trial fails the
// property, where a trial of a scenario the property does not apply to counts as holding.
// Everything else a trial draws (noise, timing, the plant's per-trial numbers) comes from the
// streams of a trial index of its own, one per sample, and is averaged over, not steered. A
// sample whose run throws counts as failing (and is counted), so the estimate errs high.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/rare_event.hpp"
#include "properties/handover_campaign.hpp"

namespace handover {

// The campaign's random choices as the estimate's inputs x (one value per input).
class CampaignInputs {
 public:
  explicit CampaignInputs(const CampaignConfig& config);
  // "scenario" (with several: a category each), then per parameter in name order "<name>.gate"
  // (with a probability: strictly between 0 and 1; category 0 lets the draw through) and
  // "<name>" (a standard normal variate for a uniform or normal, a category per choice).
  const std::vector<RareEventInput>& inputs() const { return inputs_; }
  std::vector<std::string> names() const;
  // Sample `sample`'s trial index: its streams draw the rest of the trial's randomness, and it
  // is the scenario x chose modulo the scenario count, as the campaign's trials are.
  uint64_t trial(const std::vector<double>& x, uint64_t sample) const;
  TrialParameters parameters(const std::vector<double>& x) const;
  // Input i's sampling density in the campaign's terms, for the report.
  std::string describe(size_t i, const RareEventMarginal& marginal) const;

 private:
  enum class Kind { scenario, gate, draw };
  const CampaignConfig& config_;
  std::vector<RareEventInput> inputs_;
  std::vector<Kind> kinds_;
  std::vector<std::string> parameters_;  // per input: its parameter ("" for the scenario)
};

struct CampaignRareEvent {
  std::string property;
  std::vector<std::string> inputs;          // the steered inputs (CampaignInputs::names)
  std::vector<std::string> failure_region;  // the last fitted density, an input a line
  RareEventSummary summary;
  uint64_t errored = 0;  // samples whose run threw
  double confidence = 0.95;
  double wall_time_s = 0.0;

  nlohmann::json to_json() const;
  std::string table() const;  // the stages and the estimate, for the terminal
};

// Runs the samples on `threads` oneTBB threads (0: all). Throws std::invalid_argument when the
// campaign reports no such property.
CampaignRareEvent estimate_failure_probability(const HandoverCampaign& campaign,
                                               const std::string& property, int threads,
                                               const RareEventProgress& progress = {});

}  // namespace handover
