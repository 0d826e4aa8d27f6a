#pragma once
// Fig. 14 as a campaign: trial i of the campaign is trial i mod N of cell i / N (N trials per
// cell; cells are scenarios × masses in that order). Each trial simulates the task on the
// plant, runs the estimator (or several, for a comparison) on the trace and records in its
// details what the table needs; the campaign runner runs, logs, resumes and distributes the
// trials, and properties/fig14.hpp computes the table from the log.
#include <memory>
#include <string>
#include <vector>

#include "campaign/campaign_runner.hpp"
#include "core/task.hpp"
#include "plants/plant.hpp"
#include "properties/fig14.hpp"

namespace handover {

class Fig14Campaign {
 public:
  // `variants` empty: the one estimator of `options`. The plant must outlive the campaign.
  Fig14Campaign(const Plant& plant, double sample_period_s, const TaskConfig& tasks,
                const std::string& model_path, Fig14Options options,
                std::vector<EstimatorVariant> variants = {});
  ~Fig14Campaign();

  const Fig14Options& options() const { return options_; }
  const std::vector<EstimatorVariant>& variants() const { return variants_; }
  uint64_t trials() const;  // cells × trials per cell

  // Campaign trial `trial`: trial `trial mod N` of its cell, on streams
  // (seed ⊕ hash(scenario, mass), trial mod N), the same numbers for any thread count, process
  // count and whichever other cells run. Details: scenario, mass_kg, cell, cell_trial and, with
  // one estimator, map_error_percent, mean_detection_delay_s, undetected_transitions (and the
  // verdict estimator.detects_every_transition); with several, those per variant in
  // `variants`, with each estimator's thread CPU time (a second, unrecorded replay).
  TrialOutcome operator()(uint64_t trial) const;

  // The runner's options: all trials, the given fingerprint (it guards the resume).
  CampaignOptions runner_options(const std::string& output_directory,
                                 const std::string& fingerprint, int threads) const;

  // The Fig. 14 summaries (one per variant) from the trial log in `output_directory`, with the
  // campaign's wall time.
  std::vector<Fig14Summary> report(const std::string& output_directory,
                                   const CampaignSummary& summary) const;
  // run_campaign in this process, then report.
  std::vector<Fig14Summary> run(const CampaignOptions& runner) const;

 private:
  struct Cell;
  const Plant& plant_;
  double sample_period_s_;
  Fig14Options options_;
  std::vector<EstimatorVariant> variants_;
  std::vector<std::unique_ptr<Cell>> cells_;
};

// The campaign of `options` (one estimator) run afresh in `directory` (an earlier log there is
// removed first, so nothing resumes) on options.threads threads, without progress output: for
// benchmarks and tests.
Fig14Summary run_fig14_afresh(const Plant& plant, double sample_period_s, const TaskConfig& tasks,
                              const std::string& model_path, const Fig14Options& options,
                              const std::string& directory);

// A fingerprint for a Fig. 14 campaign given by its options (not by a file): changing any of
// them, the variants or the named inputs makes it another campaign.
std::string fig14_fingerprint(const Fig14Campaign& campaign, const std::string& inputs);

}  // namespace handover
