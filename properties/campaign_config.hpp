#pragma once
// A campaign file: which plant and task, the distributions of the trial parameters and faults,
// the property suites, and how many trials (fixed, sized from a target interval, or a
// sequential test). Paths in it are relative to the file.
//
//   name: default
//   seed: 1
//   plant: endpoint                   # plant_config: optional, else the shipped one
//   task: ../task.yaml
//   model: ../pha_model.yaml
//   estimator: {name: kbest, k: 20}
//   policy: estimate-driven           # optional: overrides the task file's
//   scenarios: [transfer, missed, stuck, slipped]   # trial i runs scenarios[i mod n]
//   parameters: {object_mass_kg: {uniform: [0.55, 2.05]}, fault.command_delay_s: ...,
//                plant.unmodelled_effects.coulomb_friction_N: ...,    # sets a number of the
//                plant_scale.impedance.wam2_mass_kg: ...}             # plant's YAML, or scales it
//   suites: [../suites/estimator.yaml]
//   trials: 400                       # or target_half_width: 0.05, or sequential: {...}
//   # sequential: {property: task.safe, threshold: 0.9, indifference: 0.05, alpha: 0.05,
//   #              beta: 0.05, max_trials: 100000, batch_size: 64}  (trials run between looks)
//   confidence: 0.95
//   requirements:                     # optional: judged at `confidence` (campaign/requirement.hpp)
//     task.safe: {at_least: 0.9}      # a property the campaign reports, and P(it holds) ≥ 0.9
//     outcome.unsafe: {at_most: 0.05} # or P(it holds) ≤ 0.05: the rate of an indicator
//   failure_traces: {worst_per_property: 5, first: 10}   # optional: which failing traces to
//                                     # keep (first: all keeps every one); the defaults shown
//   rare_event: {samples_per_stage: 1000, final_samples: 2000}   # optional: --rare-event's
//                                     # cross-entropy options (campaign/rare_event.hpp)
#include <map>
#include <string>
#include <vector>

#include "campaign/campaign_runner.hpp"
#include "campaign/distribution.hpp"
#include "campaign/rare_event.hpp"
#include "core/config_overrides.hpp"
#include "core/config_schema.hpp"

namespace handover {

using TrialParameters = std::map<std::string, double>;

// Which failing trials keep their traces (properties/kept_failures.hpp): the worst of each
// property and the failing trials of lowest index.
struct KeptFailureCounts {
  size_t worst_per_property = 5;
  std::optional<size_t> first_failures = 10;  // none: every failing trial
};

struct CampaignConfig {
  std::string file;
  std::string name;
  uint64_t seed = 1;
  std::string plant = "endpoint";
  std::string plant_config;  // empty: the shipped one
  std::string task;
  std::string model;
  std::string estimator = "kbest";
  int k = 20;
  std::string policy;  // empty: the task file's
  std::vector<std::string> scenarios;
  std::map<std::string, Distribution> parameters;  // by name, drawn in name order
  std::vector<std::string> suites;
  // Fixed N, sized N or sequential, as the campaign runner takes them.
  uint64_t trials = 0;
  double target_half_width = 0.0;
  double confidence = 0.95;
  std::optional<SequentialCampaignOptions> sequential;
  std::vector<Requirement> requirements;  // in file order
  bool shrink = true;  // shrink the worst failing trial's parameters toward nominal
  KeptFailureCounts failure_traces;
  RareEventOptions rare_event;  // for --rare-event (its seed is set to the campaign's)
  std::string text;             // the file's bytes, for the fingerprint

  static CampaignConfig load(const std::string& path);
  // `text` as if read from `path` (relative file names resolve beside it).
  static CampaignConfig parse(const std::string& text, const std::string& path);
};
const ConfigSchema<CampaignConfig>& campaign_config_schema();

// The change a plant parameter (plant.<field>: set, plant_scale.<field>: scale) makes to the
// plant's config; none for the other parameters.
std::optional<NumberOverride> plant_override(const std::string& name, double value);

// The parameters other than the plant's a campaign may draw, with the fault-free value shrinking
// moves toward (none: not shrunk) and the allowed range.
struct ParameterSpec {
  std::string name;
  std::optional<double> nominal;
  Range range;
  std::string meaning;
};
const std::vector<ParameterSpec>& campaign_parameters();

}  // namespace handover
