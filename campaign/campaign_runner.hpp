#pragma once
// A parallel Monte-Carlo campaign over trials 0..N-1 of any user trial function: estimates each
// property's satisfaction probability with a Clopper-Pearson interval, for a fixed N or until
// a sequential probability ratio test on one property decides. It knows nothing of robots.
//
// Output directory:
//   campaign.json  the caller's campaign fingerprint; a resume refuses any other campaign
//   trials.jsonl   one line per finished trial, appended as trials finish
//   summary.json   written atomically at the very end, never while trials run; identical for
//                  any thread count and for a resumed run, so it holds no timing
//   timing.json    this invocation's timing (wall time, rate, trial times), also at the end
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "campaign/sequential_test.hpp"
#include "campaign/statistics.hpp"
#include "campaign/trial_executor.hpp"
#include "campaign/trial_log.hpp"

namespace handover {

enum class SampleSizeMethod { hoeffding, clopper_pearson };

struct SequentialCampaignOptions {
  std::string property;  // the verdict the test watches; every trial must report it
  SequentialTestOptions test;
  uint64_t max_trials = 100000;  // budget; reaching it without a decision leaves "continue"
  uint64_t batch_size = 64;      // trials dispatched together; only affects wasted work
};

struct CampaignOptions {
  std::string output_directory = "out";
  // Identifies the campaign (say, a hash of its configuration and seed); required.
  std::string fingerprint;
  int threads = 0;  // 0: as many as oneTBB sees (per process, under MPI)
  double confidence = 0.95;

  // Fixed-N mode: `trials` if non-zero, else sized so every interval's half-width is at most
  // `target_half_width` at `confidence`.
  uint64_t trials = 0;
  double target_half_width = 0.0;
  SampleSizeMethod sample_size_method = SampleSizeMethod::clopper_pearson;

  // Set: run under a sequential test instead, trials dispatched in index order.
  std::optional<SequentialCampaignOptions> sequential;

  bool show_progress = true;
  // nullptr: standard error, with a single updating line if it is a terminal.
  std::ostream* progress_stream = nullptr;
  double progress_interval_s = 5.0;  // between plain lines when not on a terminal
};

struct CampaignPlan {
  uint64_t trials = 0;      // fixed N, or the sequential budget
  std::string description;  // how the number was chosen, for the reports
};

// Validates `options` (std::invalid_argument) and decides how many trials to run.
CampaignPlan plan_campaign(const CampaignOptions& options);

struct PropertyEstimate {
  std::string property;
  uint64_t successes = 0;
  uint64_t trials = 0;  // trials that reported this property
  double estimate = 0.0;
  ProbabilityInterval interval;  // Clopper-Pearson at the campaign's confidence
};

struct SequentialOutcome {
  std::string property;
  SequentialTestOptions test;
  SequentialDecision decision = SequentialDecision::continue_testing;
  uint64_t trials = 0;  // trials 0..trials-1 were used; later ones are discarded
  double log_likelihood_ratio = 0.0;
};

struct CampaignTiming {
  uint64_t resumed_trials = 0;  // taken from an earlier run's trial log
  uint64_t trials_run = 0;      // run by this invocation (discarded ones included)
  double wall_time_s = 0.0;
  double trials_per_s = 0.0;
  double mean_trial_time_s = 0.0;
  double max_trial_time_s = 0.0;
};

struct CampaignSummary {
  std::string fingerprint;
  CampaignPlan plan;
  double confidence = 0.95;
  uint64_t trials = 0;                       // trials the estimates use
  std::vector<PropertyEstimate> properties;  // sorted by property name
  std::optional<SequentialOutcome> sequential;
  CampaignTiming timing;

  // The content of summary.json: everything but the timing.
  nlohmann::json to_json() const;
  // A table: property, successes/trials, estimate, interval; then the test and timing.
  std::string BriefReport() const;
};

// Runs (or resumes) the campaign and writes the output directory. A trial that throws stops
// the campaign with std::runtime_error naming the trial; the trials finished so far stay in
// the log, so a rerun resumes from there.
CampaignSummary run_campaign(const CampaignOptions& options, const TrialFunction& run_trial);
// The same with the trials run by `executor` (MPI ranks, say) rather than this process's
// threads; `options.threads` is then the executor's business.
CampaignSummary run_campaign(const CampaignOptions& options, TrialExecutor& executor);

}  // namespace handover
