#include "campaign/campaign_runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "campaign/index_order.hpp"
#include "campaign/progress_reporter.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace handover {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string format_number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string format_percent(double fraction) { return format_number(100.0 * fraction) + "%"; }

void write_json_atomically(const fs::path& path, const nlohmann::json& value) {
  AtomicFile file(path.string());
  file.stream() << value.dump(2) << '\n';
  file.commit();
}

// Matches the directory to this campaign (writing campaign.json for a new one) and removes any
// summary of an earlier run so none is mistaken for this run's. A refusal leaves the directory
// as it was: nothing is removed or written before the directory is known to hold this campaign
// (or none).
void prepare_output_directory(const CampaignOptions& options) {
  const fs::path directory(options.output_directory);
  if (std::error_code ignored; fs::exists(directory, ignored) && !fs::is_directory(directory)) {
    throw InputError(directory.string(), 0, "",
                     "is not a directory; expected the campaign's output directory");
  }
  fs::create_directories(directory);
  const fs::path campaign_path = directory / "campaign.json";
  const fs::path trials_path = directory / "trials.jsonl";

  if (fs::exists(campaign_path)) {
    std::ifstream file(campaign_path);
    const nlohmann::json campaign = nlohmann::json::parse(file, nullptr, false);
    if (!campaign.is_object() || !campaign.contains("fingerprint") ||
        !campaign["fingerprint"].is_string()) {
      throw InputError(campaign_path.string(), 0, "fingerprint", "missing or not a string");
    }
    const auto found = campaign["fingerprint"].get<std::string>();
    if (found != options.fingerprint) {
      throw InputError(campaign_path.string(), 0, "fingerprint",
                       "this directory holds campaign '" + found + "', not '" +
                           options.fingerprint +
                           "'; refusing to resume a different campaign (choose another output "
                           "directory or delete this one)");
    }
  } else if (fs::exists(trials_path)) {
    throw InputError(trials_path.string(), 0, "",
                     "no campaign.json beside it, so it cannot be matched to this campaign "
                     "(choose another output directory or delete this one)");
  } else {
    nlohmann::json campaign = {{"fingerprint", options.fingerprint}};
    if (!options.description.is_null()) campaign["campaign"] = options.description;
    write_json_atomically(campaign_path, campaign);
  }
  fs::remove(directory / "summary.json");
  fs::remove(directory / "timing.json");
}

// What the estimates take from the trials, in index order: verdict counts, the errors, the
// sequential test and the caller's use_trial. Under a sequential test only the trials up to its
// decision count; otherwise those below the plan.
class UsedTrials {
 public:
  UsedTrials(const CampaignOptions& options, uint64_t planned)
      : options_(options), planned_(planned) {
    if (options.sequential) test_.emplace(options.sequential->test);
  }

  void take(const TrialRecord& record) {
    if (record.index >= planned_ || !deciding()) return;
    if (test_) {
      const std::string& property = options_.sequential->property;
      const auto verdict = record.outcome.verdicts.find(property);
      if (verdict == record.outcome.verdicts.end()) {
        throw std::runtime_error("trial " + std::to_string(record.index) +
                                 " reports no verdict for the sequential test's property '" +
                                 property + "'");
      }
      test_->add(verdict->second);
    }
    ++trials_;
    for (const auto& [property, held] : record.outcome.verdicts) {
      Count& count = counts_[property];
      ++count.trials;
      if (held) ++count.successes;
    }
    if (is_error(record.outcome)) {
      const nlohmann::json& details = record.outcome.details;
      errors_.push_back({record.index,
                         details["error"].is_string() ? details["error"].get<std::string>()
                                                      : details["error"].dump(),
                         details.contains("reproduce") && details["reproduce"].is_string()
                             ? details["reproduce"].get<std::string>()
                             : std::string()});
    }
    if (options_.use_trial) options_.use_trial(record);
  }

  // Whether more trials can change the estimates: always in fixed-N mode, until the decision
  // under a sequential test.
  bool deciding() const {
    return !test_ || test_->decision() == SequentialDecision::continue_testing;
  }
  uint64_t trials() const { return trials_; }
  const std::vector<TrialError>& errors() const { return errors_; }
  const std::optional<SequentialProbabilityRatioTest>& test() const { return test_; }

  std::vector<PropertyEstimate> estimates() const {
    std::vector<PropertyEstimate> result;
    for (const auto& [property, count] : counts_) {
      PropertyEstimate estimate;
      estimate.property = property;
      estimate.successes = count.successes;
      estimate.trials = count.trials;
      estimate.estimate = static_cast<double>(count.successes) / count.trials;
      estimate.interval =
          clopper_pearson_interval(count.successes, count.trials, options_.confidence);
      result.push_back(estimate);
    }
    return result;
  }

 private:
  struct Count {
    uint64_t successes = 0, trials = 0;
  };
  const CampaignOptions& options_;
  uint64_t planned_;
  uint64_t trials_ = 0;
  std::map<std::string, Count> counts_;  // sorted by property name, as the summary wants
  std::vector<TrialError> errors_;       // by index
  std::optional<SequentialProbabilityRatioTest> test_;
};

// Everything trials share while they run; every member is guarded by `mutex_`. It holds no
// record for long: each goes to the log as it arrives and to UsedTrials in index order.
class CampaignState {
 public:
  // Reads the trials an earlier run of the same campaign logged, then appends to that log.
  CampaignState(const CampaignOptions& options, const fs::path& trials_path, uint64_t planned)
      : used_(options, planned), order_([this](const TrialRecord& r) { used_.take(r); }) {
    progress_.total = planned;
    if (fs::exists(trials_path)) {
      // Trials beyond this plan (an earlier run planned more) stay in the log but are not used.
      read_trial_log(trials_path.string(), [&](TrialRecord record) {
        if (record.index >= planned) return;
        mark_finished(record.index);
        ++progress_.done;
        if (any_requirement_failed(record.outcome)) ++progress_.failures;
        order_.add(std::move(record));
      });
    }
    log_.emplace(trials_path.string());
    if (options.show_progress) {
      std::ostream& stream = options.progress_stream ? *options.progress_stream : std::cerr;
      const bool terminal = options.progress_stream == nullptr && ::isatty(2);
      reporter_ = std::make_unique<ProgressReporter>(stream, terminal, options.progress_interval_s);
    }
  }

  bool finished(uint64_t index) const { return index < finished_.size() && finished_[index]; }
  uint64_t resumed() const { return progress_.done - progress_.run_now; }
  const UsedTrials& used() const { return used_; }

  void start_clock() { start_ = Clock::now(); }

  // Runs `indices` on `executor`, logging each trial as it finishes.
  void run(TrialExecutor& executor, const std::vector<uint64_t>& indices) {
    executor.run(indices, [this](TrialRecord record) { add(std::move(record)); });
  }

  void finish() {
    if (reporter_) reporter_->finish(progress_);
  }

  CampaignTiming timing() const {
    CampaignTiming timing;
    timing.resumed_trials = resumed();
    timing.trials_run = progress_.run_now;
    timing.wall_time_s = seconds_since(start_);
    if (timing.trials_run > 0) {
      const double trials_run = static_cast<double>(timing.trials_run);
      timing.trials_per_s = trials_run / timing.wall_time_s;
      timing.mean_trial_time_s = total_trial_time_s_ / trials_run;
      timing.max_trial_time_s = max_trial_time_s_;
    }
    return timing;
  }

 private:
  void add(TrialRecord record) {
    const std::lock_guard<std::mutex> lock(mutex_);
    log_->append(record);
    mark_finished(record.index);
    ++progress_.done;
    ++progress_.run_now;
    if (any_requirement_failed(record.outcome)) ++progress_.failures;
    total_trial_time_s_ += record.duration_s;
    max_trial_time_s_ = std::max(max_trial_time_s_, record.duration_s);
    order_.add(std::move(record));
    if (reporter_) {
      progress_.elapsed_s = seconds_since(start_);
      reporter_->report(progress_);
    }
  }

  // Grown as trials finish, so a large sequential budget costs nothing until it is used.
  void mark_finished(uint64_t index) {
    if (index >= finished_.size())
      finished_.resize(std::max<uint64_t>(index + 1, 2 * finished_.size()));
    finished_[index] = true;
  }

  std::mutex mutex_;
  UsedTrials used_;
  IndexOrder order_;
  std::optional<TrialLogWriter> log_;
  std::vector<bool> finished_;
  CampaignProgress progress_;
  std::unique_ptr<ProgressReporter> reporter_;
  Clock::time_point start_ = Clock::now();
  double total_trial_time_s_ = 0.0;
  double max_trial_time_s_ = 0.0;
};

// Up to `batch_size` unfinished indices from `next` on, below `budget`; advances `next`.
std::vector<uint64_t> next_batch(const CampaignState& state, uint64_t& next, uint64_t budget,
                                 uint64_t batch_size) {
  std::vector<uint64_t> batch;
  for (; next < budget && batch.size() < batch_size; ++next) {
    if (!state.finished(next)) batch.push_back(next);
  }
  return batch;
}

nlohmann::json timing_to_json(const CampaignTiming& timing) {
  return {{"resumed_trials", timing.resumed_trials},
          {"trials_run", timing.trials_run},
          {"wall_time_s", timing.wall_time_s},
          {"trials_per_s", timing.trials_per_s},
          {"mean_trial_time_s", timing.mean_trial_time_s},
          {"max_trial_time_s", timing.max_trial_time_s}};
}

}  // namespace

CampaignPlan plan_campaign(const CampaignOptions& options) {
  if (options.fingerprint.empty()) {
    throw std::invalid_argument("a campaign needs a fingerprint to guard its resume");
  }
  if (options.output_directory.empty()) {
    throw std::invalid_argument("a campaign needs an output directory");
  }
  if (options.threads < 0) throw std::invalid_argument("threads must be 0 (automatic) or more");
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw std::invalid_argument("confidence must lie in (0, 1)");
  }
  for (const Requirement& requirement : options.requirements) {
    if (requirement.property.empty() ||
        !(requirement.threshold >= 0.0 && requirement.threshold <= 1.0)) {
      throw std::invalid_argument("a requirement needs a property and a threshold in [0, 1]");
    }
  }
  if (options.sequential) {
    const SequentialCampaignOptions& sequential = *options.sequential;
    if (options.trials != 0 || options.target_half_width != 0.0) {
      throw std::invalid_argument("set a fixed N or a sequential test, not both");
    }
    if (sequential.property.empty() || sequential.max_trials == 0 || sequential.batch_size == 0) {
      throw std::invalid_argument("a sequential test needs a property, a budget and a batch size");
    }
    const SequentialTestOptions& test = sequential.test;
    [[maybe_unused]] const SequentialProbabilityRatioTest validated(test);  // throws if invalid
    return {sequential.max_trials,
            "sequential test on '" + sequential.property +
                "': H0 p >= " + format_number(test.threshold + test.indifference) +
                " against H1 p <= " + format_number(test.threshold - test.indifference) +
                ", alpha " + format_number(test.alpha) + ", beta " + format_number(test.beta) +
                ", budget " + std::to_string(sequential.max_trials) + " trials"};
  }
  if (options.trials > 0) return {options.trials, std::to_string(options.trials) + " trials"};
  if (options.target_half_width == 0.0) {
    throw std::invalid_argument("set trials, target_half_width or a sequential test");
  }
  const bool hoeffding = options.sample_size_method == SampleSizeMethod::hoeffding;
  const uint64_t trials =
      hoeffding ? hoeffding_sample_size(options.target_half_width, options.confidence)
                : clopper_pearson_sample_size(options.target_half_width, options.confidence);
  return {trials, std::to_string(trials) + " trials (" +
                      (hoeffding ? "Chernoff-Hoeffding" : "Clopper-Pearson worst case") +
                      " for half-width " + format_number(options.target_half_width) + " at " +
                      format_percent(options.confidence) + " confidence)"};
}

TrialFunction recording_errors(TrialFunction run_trial) {
  return [run_trial = std::move(run_trial)](uint64_t index) {
    try {
      return run_trial(index);
    } catch (const std::exception& error) {
      TrialOutcome outcome;
      outcome.details = {{"error", error.what()}};
      return outcome;
    }
  };
}

bool is_error(const TrialOutcome& outcome) {
  return outcome.details.is_object() && outcome.details.contains("error");
}

CampaignSummary run_campaign(const CampaignOptions& options, const TrialFunction& run_trial) {
  ThreadTrialExecutor executor(options.threads, recording_errors(run_trial));
  return run_campaign(options, executor);
}

CampaignSummary run_campaign(const CampaignOptions& options, TrialExecutor& executor) {
  CampaignSummary summary;
  summary.fingerprint = options.fingerprint;
  summary.plan = plan_campaign(options);
  summary.confidence = options.confidence;

  const fs::path directory(options.output_directory);
  prepare_output_directory(options);
  CampaignState state(options, directory / "trials.jsonl", summary.plan.trials);
  if (options.show_progress) {
    std::ostream& stream = options.progress_stream ? *options.progress_stream : std::cerr;
    stream << "campaign '" << options.fingerprint << "': " << summary.plan.description << ", "
           << state.resumed() << " already done in " << options.output_directory << "\n";
  }

  state.start_clock();
  const uint64_t batch_size =
      options.sequential ? options.sequential->batch_size : summary.plan.trials;
  for (uint64_t next = 0; state.used().deciding() && next < summary.plan.trials;)
    state.run(executor, next_batch(state, next, summary.plan.trials, batch_size));
  state.finish();

  const UsedTrials& used = state.used();
  summary.trials = used.trials();
  if (const auto& test = used.test())
    summary.sequential =
        SequentialOutcome{options.sequential->property, options.sequential->test, test->decision(),
                          test->trials(), test->log_likelihood_ratio()};
  summary.properties = used.estimates();
  for (const Requirement& requirement : options.requirements) {
    const auto estimate =
        std::find_if(summary.properties.begin(), summary.properties.end(),
                     [&](const PropertyEstimate& e) { return e.property == requirement.property; });
    const bool reported = estimate != summary.properties.end();
    summary.requirements.push_back(
        judge_requirement(requirement, reported ? estimate->successes : 0,
                          reported ? estimate->trials : 0, summary.trials, options.confidence));
  }
  summary.errors = used.errors();
  summary.timing = state.timing();
  write_json_atomically(directory / "summary.json", summary.to_json());
  write_json_atomically(directory / "timing.json", timing_to_json(summary.timing));
  return summary;
}

nlohmann::json CampaignSummary::to_json() const {
  nlohmann::json properties_json = nlohmann::json::object();
  for (const PropertyEstimate& estimate : properties) {
    properties_json[estimate.property] = {
        {"successes", estimate.successes},
        {"trials", estimate.trials},
        {"estimate", estimate.estimate},
        {"interval", {{"lower", estimate.interval.lower}, {"upper", estimate.interval.upper}}},
        {"confidence", confidence}};
  }
  nlohmann::json value = {{"fingerprint", fingerprint},
                          {"plan", {{"trials", plan.trials}, {"description", plan.description}}},
                          {"confidence", confidence},
                          {"trials", trials},
                          {"properties", properties_json}};
  if (!errors.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const TrialError& e : errors) {
      nlohmann::json entry = {{"trial", e.index}, {"error", e.message}};
      if (!e.reproduce.empty()) entry["reproduce"] = e.reproduce;
      list.push_back(entry);
    }
    value["errored_trials"] = errors.size();
    value["errors"] = list;
  }
  if (!requirements.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const RequirementResult& result : requirements) list.push_back(result.to_json());
    value["requirements"] = list;
  }
  if (sequential) {
    value["sequential"] = {{"property", sequential->property},
                           {"threshold", sequential->test.threshold},
                           {"indifference", sequential->test.indifference},
                           {"alpha", sequential->test.alpha},
                           {"beta", sequential->test.beta},
                           {"decision", to_string(sequential->decision)},
                           {"trials", sequential->trials},
                           {"log_likelihood_ratio", sequential->log_likelihood_ratio}};
  }
  return value;
}

std::string CampaignSummary::BriefReport() const {
  std::ostringstream report;
  report << "Campaign '" << fingerprint << "': " << plan.description << "; estimates use " << trials
         << " trials, Clopper-Pearson intervals at " << format_percent(confidence) << "\n";
  size_t name_width = 8;
  for (const PropertyEstimate& estimate : properties) {
    name_width = std::max(name_width, estimate.property.size());
  }
  char line[256];
  std::snprintf(line, sizeof line, "%-*s  %16s  %8s  %s\n", static_cast<int>(name_width),
                "property", "successes/trials", "estimate", "interval");
  report << line;
  for (const PropertyEstimate& estimate : properties) {
    const std::string ratio =
        std::to_string(estimate.successes) + "/" + std::to_string(estimate.trials);
    std::snprintf(line, sizeof line, "%-*s  %16s  %8.4f  [%.4f, %.4f]\n",
                  static_cast<int>(name_width), estimate.property.c_str(), ratio.c_str(),
                  estimate.estimate, estimate.interval.lower, estimate.interval.upper);
    report << line;
  }
  if (sequential) {
    report << "Sequential test on '" << sequential->property
           << "': " << to_string(sequential->decision) << " after " << sequential->trials
           << " trials\n";
  }
  if (!requirements.empty()) {
    report << requirements_table(requirements, confidence);
  }
  if (!errors.empty()) {
    report << errors.size() << " trial" << (errors.size() == 1 ? "" : "s")
           << " threw (recorded as errors, no verdicts):\n";
    for (const TrialError& e : errors) {
      report << "  trial " << e.index << ": " << e.message << "\n";
      if (!e.reproduce.empty()) report << "    reproduce: " << e.reproduce << "\n";
    }
  }
  std::snprintf(line, sizeof line,
                "Timing: %.3g s wall, %.3g trials/s, trial mean %.3g s, max %.3g s "
                "(%llu run, %llu resumed)\n",
                timing.wall_time_s, timing.trials_per_s, timing.mean_trial_time_s,
                timing.max_trial_time_s, static_cast<unsigned long long>(timing.trials_run),
                static_cast<unsigned long long>(timing.resumed_trials));
  report << line;
  return report.str();
}

}  // namespace handover
