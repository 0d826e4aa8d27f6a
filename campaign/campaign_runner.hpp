#pragma once
// A parallel Monte-Carlo campaign over trials 0..N-1 of any user trial function: estimates each
// property's satisfaction probability with a Clopper-Pearson interval, for a fixed N or until
// a sequential probability ratio test on one property decides. It knows nothing of robots.
//
// Output directory:
//   campaign.json  the caller's campaign fingerprint; a resume refuses any other campaign
//   trials.jsonl   one line per finished trial, appended as trials finish
//
// Memory does not grow with the number of trials (but for a bit per trial): the estimates are
// counts, reduced in index order (campaign/index_order.hpp), and a resume reads the log in one
// streaming pass.
//   summary.json   written atomically at the very end, never while trials run; identical for
//                  any thread count and for a resumed run, so it holds no timing
//   timing.json    this invocation's timing (wall time, rate, trial times), also at the end
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "campaign/requirement.hpp"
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
  // What the campaign is, for readers of campaign.json (handover diff): written with the
  // fingerprint when the directory is new.
  nlohmann::json description;
  int threads = 0;  // 0: as many as oneTBB sees (per process, under MPI)
  double confidence = 0.95;

  // Fixed-N mode: `trials` if non-zero, else sized so every interval's half-width is at most
  // `target_half_width` at `confidence`.
  uint64_t trials = 0;
  double target_half_width = 0.0;
  SampleSizeMethod sample_size_method = SampleSizeMethod::clopper_pearson;

  // Set: run under a sequential test instead, trials dispatched in index order.
  std::optional<SequentialCampaignOptions> sequential;

  // Judged on the final estimates (requirement.hpp); summary.json has "requirements" only when
  // there are some.
  std::vector<Requirement> requirements;

  // Called once for each trial the estimates use, resumed ones included, in index order and one
  // call at a time: reports that reduce the trials as they come instead of holding them all.
  std::function<void(const TrialRecord&)> use_trial;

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

// A trial that threw: recorded, not fatal (its outcome's details hold `error` and, when the
// trial function knows one, `reproduce`: a command line that reruns it).
struct TrialError {
  uint64_t index = 0;
  std::string message;
  std::string reproduce;
};

// Wraps a trial function so that a trial that throws std::exception returns an outcome with no
// verdicts and details {"error": what()} instead: the campaign records it and goes on.
TrialFunction recording_errors(TrialFunction run_trial);
// Whether a trial record is one of those.
bool is_error(const TrialOutcome& outcome);

struct CampaignSummary {
  std::string fingerprint;
  CampaignPlan plan;
  double confidence = 0.95;
  uint64_t trials = 0;                       // trials the estimates use
  std::vector<PropertyEstimate> properties;  // sorted by property name
  std::optional<SequentialOutcome> sequential;
  std::vector<TrialError> errors;  // trials (of those the estimates use) that threw, by index
  std::vector<RequirementResult> requirements;  // in the options' order
  CampaignTiming timing;

  // The content of summary.json: everything but the timing.
  nlohmann::json to_json() const;
  // A table: property, successes/trials, estimate, interval; then the test, the requirements'
  // verdicts, the errors and the timing.
  std::string BriefReport() const;
};

// Runs (or resumes) the campaign and writes the output directory. A trial that throws is
// recorded as an error (recording_errors: its message in trials.jsonl, summary.json's `errors`
// and the brief report) and the campaign goes on; its verdicts are missing, so the estimates
// count the trials that finished. A resume keeps errored trials as they were recorded.
CampaignSummary run_campaign(const CampaignOptions& options, const TrialFunction& run_trial);
// The same with the trials run by `executor` (MPI ranks, say) rather than this process's
// threads; `options.threads` is then the executor's business (give it a trial function wrapped
// in recording_errors for the same behaviour; an executor that throws still stops the campaign).
CampaignSummary run_campaign(const CampaignOptions& options, TrialExecutor& executor);

}  // namespace handover
