#pragma once
// An ARCH-COMP-style falsification report of a hand-over campaign: R runs per property, each
// with its own seed (a run stops at its first falsification when the search options say so, as
// ARCH-COMP's do); per property the falsification rate, the simulations to the first
// falsification (mean, median, min, max over the falsified runs) and the wall time.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "properties/campaign_falsification.hpp"

namespace handover {

struct FalsificationReportOptions {
  std::vector<std::string> properties;
  uint64_t trial = 0;        // the trial whose streams every run keeps fixed
  uint64_t repetitions = 1;  // runs per property; run r searches with seed search.seed + r
  FalsificationOptions search;
  int threads = 0;  // runs in parallel (one run alone evaluates its batches on them); 0: all
};

struct FalsificationRun {
  CampaignFalsification found;
  double wall_time_s = 0.0;
};

struct FalsificationRates {
  std::string property;
  uint64_t runs = 0;
  uint64_t falsified = 0;
  // Simulations up to the first falsification, over the falsified runs (0 when none is).
  double mean_simulations = 0.0;
  double median_simulations = 0.0;
  uint64_t min_simulations = 0;
  uint64_t max_simulations = 0;
  double wall_time_s = 0.0;  // summed over the property's runs
};

struct FalsificationReport {
  Optimiser optimiser = Optimiser::compass;
  uint64_t budget = 0;
  std::vector<FalsificationRun> runs;  // per property in the options' order, then per seed
  double wall_time_s = 0.0;            // of the whole report

  std::vector<FalsificationRates> rates() const;
  std::string table() const;
  nlohmann::json to_json() const;
};

// Throws std::invalid_argument as falsify() does (an unknown property, no parameter to vary).
FalsificationReport run_falsification_report(const HandoverCampaign& campaign,
                                             const FalsificationReportOptions& options);

}  // namespace handover
