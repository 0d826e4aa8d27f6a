#pragma once
// The hand-over campaign: trial i draws its parameters and faults from (seed, i), runs the task
// on the plant with the estimator and executive in the loop, and checks the property suites and
// the task outcome. Constant after construction, so trials run concurrently.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/task.hpp"
#include "plants/plant_factory.hpp"
#include "properties/campaign_config.hpp"
#include "properties/failure_traces.hpp"
#include "properties/property_suite.hpp"
#include "simulation/online_trial.hpp"

namespace handover {

struct HandoverTrial {
  std::string scenario;
  TrialParameters parameters;
  OnlineTrial run;
  TrialOutcome outcome;  // verdicts and details, as the campaign runner records them
};

class HandoverCampaign {
 public:
  explicit HandoverCampaign(CampaignConfig config);

  const CampaignConfig& config() const { return config_; }
  // The names of the verdicts this campaign's trials may report (some only in some scenarios):
  // the suites' properties, the task's requirements and outcome indicators, physics.*.
  std::vector<std::string> property_names() const;
  // Throws std::invalid_argument, with the nearest name or the list, unless it is one of them.
  void check_property_name(const std::string& property) const;
  TrialParameters draw_parameters(uint64_t trial) const;
  // Trial `trial` with the given parameters (drawn, or changed while shrinking).
  HandoverTrial run(uint64_t trial, const TrialParameters& parameters) const;
  // Trial `trial` as the campaign runner calls it; a failing trial's trace is offered to
  // `failure_traces` when given.
  TrialOutcome operator()(uint64_t trial, FailureTraces* failure_traces = nullptr) const;

  // The campaign runner's options for this campaign (fingerprint from the file's bytes).
  CampaignOptions runner_options(const std::string& output_directory, int threads) const;

 private:
  CampaignConfig config_;
  TaskConfig tasks_;
  PlantFactory plant_;
  PlantChoice nominal_plant_;  // for trials that change none of the plant's numbers
  std::vector<PropertySuite> suites_;
};

// The robustness of `property` in a hand-over trial's outcome: its margin when the trial recorded
// a finite one, else +inf when it held and −inf when it failed; none when the trial (an errored
// one, or a scenario the property does not apply to) gave no verdict for it.
std::optional<double> property_robustness(const TrialOutcome& outcome, const std::string& property);

}  // namespace handover
