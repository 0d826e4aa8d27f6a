#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <thread>

#include "campaign/campaign_runner.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "core/text_file.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

constexpr uint64_t kSeed = 42;

// A synthetic campaign: "grasp_held" holds with probability 0.8, "no_drop" with 0.97.
TrialOutcome synthetic_trial(uint64_t index) {
  RandomStream stream(kSeed, index, RandomPurpose::campaign_parameters);
  const double mass_kg = stream.uniform(0.1, 2.0);
  TrialOutcome outcome;
  outcome.verdicts["grasp_held"] = stream.uniform(0, 1) < 0.8;
  outcome.verdicts["no_drop"] = stream.uniform(0, 1) < 0.97;
  outcome.details["mass_kg"] = mass_kg;
  return outcome;
}

CampaignOptions fixed_options(const std::string& directory, uint64_t trials, int threads) {
  CampaignOptions options;
  options.output_directory = directory;
  options.fingerprint = "synthetic-seed-42";
  options.threads = threads;
  options.trials = trials;
  options.show_progress = false;
  return options;
}

CampaignOptions sequential_options(const std::string& directory, uint64_t batch_size, int threads) {
  CampaignOptions options = fixed_options(directory, 0, threads);
  // p = 0.8 lies well below H0's 0.9, so the test accepts H1 after a few dozen trials.
  options.sequential = SequentialCampaignOptions{
      .property = "grasp_held",
      .test = {.threshold = 0.87, .indifference = 0.03, .alpha = 0.05, .beta = 0.05},
      .max_trials = 1000,
      .batch_size = batch_size};
  return options;
}

TEST(CampaignRunner, SummaryIsIdenticalForAnyThreadCount) {
  testing::TempDir directory;
  CampaignSummary one = run_campaign(fixed_options(directory.file("one"), 200, 1), synthetic_trial);
  // Uneven trial times make the two threads finish trials out of index order.
  CampaignSummary two =
      run_campaign(fixed_options(directory.file("two"), 200, 2), [](uint64_t index) {
        std::this_thread::sleep_for(std::chrono::microseconds(100 * (index % 4)));
        return synthetic_trial(index);
      });
  EXPECT_EQ(read_text_file(directory.file("one/summary.json")),
            read_text_file(directory.file("two/summary.json")));
  ASSERT_EQ(one.properties.size(), 2u);
  EXPECT_EQ(one.properties[0].property, "grasp_held");
  EXPECT_EQ(one.properties[0].trials, 200u);
  EXPECT_NEAR(one.properties[0].estimate, 0.8, 0.1);
  EXPECT_LT(one.properties[0].interval.lower, one.properties[0].estimate);
  EXPECT_EQ(two.timing.trials_run, 200u);
  EXPECT_GT(two.timing.trials_per_s, 0.0);
  EXPECT_TRUE(std::filesystem::exists(directory.file("two/timing.json")));
}

TEST(CampaignRunner, ResumeAfterAKillGivesTheSameSummary) {
  testing::TempDir directory;
  run_campaign(fixed_options(directory.file("clean"), 50, 2), synthetic_trial);
  const std::string resumed = directory.file("resumed");
  run_campaign(fixed_options(resumed, 50, 2), synthetic_trial);

  // Simulate a kill: keep 20 whole lines and half of the 21st, and no summary.
  std::istringstream lines(read_text_file(resumed + "/trials.jsonl"));
  std::string line, kept;
  for (int count = 0; count < 20 && std::getline(lines, line); ++count) kept += line + "\n";
  std::getline(lines, line);
  kept += line.substr(0, line.size() / 2);
  std::ofstream(resumed + "/trials.jsonl") << kept;
  std::filesystem::remove(resumed + "/summary.json");

  std::atomic<int> calls = 0;
  CampaignSummary summary = run_campaign(fixed_options(resumed, 50, 2), [&](uint64_t index) {
    ++calls;
    return synthetic_trial(index);
  });
  EXPECT_EQ(calls, 30);
  EXPECT_EQ(summary.timing.resumed_trials, 20u);
  EXPECT_EQ(read_text_file(resumed + "/summary.json"),
            read_text_file(directory.file("clean/summary.json")));
}

// Reports that reduce the trials as they come see each used trial once, in index order, resumed
// ones included, whatever order the threads finish them in.
TEST(CampaignRunner, UseTrialSeesEveryUsedTrialOnceInIndexOrder) {
  testing::TempDir directory;
  const std::string output = directory.file("out");
  auto uneven = [](uint64_t index) {
    std::this_thread::sleep_for(std::chrono::microseconds(200 * (index % 5)));
    return synthetic_trial(index);
  };
  run_campaign(fixed_options(output, 30, 2), uneven);
  // Keep the log's first 12 lines (trials finished out of order) to resume from.
  std::istringstream lines(read_text_file(output + "/trials.jsonl"));
  std::string line, kept;
  for (int count = 0; count < 12 && std::getline(lines, line); ++count) kept += line + "\n";
  std::ofstream(output + "/trials.jsonl") << kept;
  CampaignOptions options = fixed_options(output, 60, 3);
  std::vector<uint64_t> seen;
  options.use_trial = [&](const TrialRecord& record) { seen.push_back(record.index); };
  run_campaign(options, uneven);
  std::vector<uint64_t> expected(60);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(seen, expected);
}

// A sequential test's used trials end at its decision: later ones were run but are not used.
TEST(CampaignRunner, UseTrialStopsAtTheSequentialDecision) {
  testing::TempDir directory;
  CampaignOptions options = sequential_options(directory.file("out"), 16, 2);
  uint64_t seen = 0;
  options.use_trial = [&](const TrialRecord& record) { EXPECT_EQ(record.index, seen++); };
  const CampaignSummary summary = run_campaign(options, synthetic_trial);
  EXPECT_EQ(seen, summary.trials);
  EXPECT_GT(summary.timing.trials_run, summary.trials);
}

TEST(CampaignRunner, RefusesToResumeADifferentCampaign) {
  testing::TempDir directory;
  run_campaign(fixed_options(directory.file("out"), 5, 1), synthetic_trial);
  CampaignOptions other = fixed_options(directory.file("out"), 5, 1);
  other.fingerprint = "another-campaign";
  try {
    run_campaign(other, synthetic_trial);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "fingerprint");
    EXPECT_NE(std::string(error.what()).find("holds campaign 'synthetic-seed-42'"),
              std::string::npos);
  }
}

// Every file of an output directory, by name, with its bytes.
std::map<std::string, std::string> directory_contents(const std::string& directory) {
  std::map<std::string, std::string> contents;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(directory))
    if (entry.is_regular_file()) contents[entry.path().string()] = read_text_file(entry.path());
  return contents;
}

// Issue 25, finding 1: a refused resume deleted summary.json and timing.json.
TEST(CampaignRunner, ARefusedResumeLeavesTheResultsAsTheyWere) {
  testing::TempDir directory;
  const std::string output = directory.file("out");
  run_campaign(fixed_options(output, 5, 1), synthetic_trial);
  const auto before = directory_contents(output);
  ASSERT_TRUE(before.count(output + "/summary.json"));
  ASSERT_TRUE(before.count(output + "/timing.json"));
  CampaignOptions other = fixed_options(output, 5, 1);
  other.fingerprint = "another-campaign";
  EXPECT_THROW(run_campaign(other, synthetic_trial), InputError);
  EXPECT_EQ(directory_contents(output), before);

  // A log without its campaign.json is refused the same way.
  std::filesystem::remove(output + "/campaign.json");
  const auto without_campaign = directory_contents(output);
  EXPECT_THROW(run_campaign(fixed_options(output, 5, 1), synthetic_trial), InputError);
  EXPECT_EQ(directory_contents(output), without_campaign);

  // So is an unreadable campaign.json.
  std::ofstream(output + "/campaign.json") << "not json";
  const auto unreadable = directory_contents(output);
  EXPECT_THROW(run_campaign(fixed_options(output, 5, 1), synthetic_trial), InputError);
  EXPECT_EQ(directory_contents(output), unreadable);
}

TEST(CampaignRunner, AnOutputThatIsAFileIsRefusedAndKept) {
  testing::TempDir directory;
  const std::string output = directory.write("out", "precious\n");
  EXPECT_THROW(run_campaign(fixed_options(output, 5, 1), synthetic_trial), InputError);
  EXPECT_EQ(read_text_file(output), "precious\n");
}

TEST(CampaignRunner, NoSummaryIsVisibleWhileTrialsRun) {
  testing::TempDir directory;
  const std::string output = directory.file("out");
  run_campaign(fixed_options(output, 10, 2), synthetic_trial);
  std::atomic<bool> summary_seen = false;
  run_campaign(fixed_options(output, 20, 2), [&](uint64_t index) {
    if (std::filesystem::exists(output + "/summary.json")) summary_seen = true;
    return synthetic_trial(index);
  });
  EXPECT_FALSE(summary_seen);
  EXPECT_TRUE(std::filesystem::exists(output + "/summary.json"));
}

TEST(CampaignRunner, SizesTheCampaignFromTheTargetHalfWidth) {
  CampaignOptions options = fixed_options("out", 0, 1);
  options.target_half_width = 0.05;
  EXPECT_EQ(plan_campaign(options).trials, clopper_pearson_sample_size(0.05, 0.95));
  options.sample_size_method = SampleSizeMethod::hoeffding;
  const CampaignPlan plan = plan_campaign(options);
  EXPECT_EQ(plan.trials, hoeffding_sample_size(0.05, 0.95));
  EXPECT_EQ(plan.description,
            "738 trials (Chernoff-Hoeffding for half-width 0.05 at 95% confidence)");
  options.target_half_width = 0.0;
  EXPECT_THROW(plan_campaign(options), std::invalid_argument);
}

TEST(CampaignRunner, SequentialDecisionDoesNotDependOnThreadsOrBatches) {
  testing::TempDir directory;
  CampaignSummary reference =
      run_campaign(sequential_options(directory.file("serial"), 1, 1), synthetic_trial);
  ASSERT_TRUE(reference.sequential);
  EXPECT_EQ(reference.sequential->decision, SequentialDecision::accept_alternative);
  EXPECT_LT(reference.trials, 1000u);
  EXPECT_EQ(reference.properties[0].trials, reference.trials);
  EXPECT_EQ(reference.timing.trials_run, reference.trials);

  CampaignSummary batched =
      run_campaign(sequential_options(directory.file("batched"), 16, 2), synthetic_trial);
  // Trials past the decision were run but are discarded from the summary.
  EXPECT_GE(batched.timing.trials_run, batched.trials);
  EXPECT_EQ(read_text_file(directory.file("serial/summary.json")),
            read_text_file(directory.file("batched/summary.json")));
}

TEST(CampaignRunner, SequentialResumeGivesTheSameSummary) {
  testing::TempDir directory;
  run_campaign(sequential_options(directory.file("clean"), 8, 2), synthetic_trial);
  const std::string resumed = directory.file("resumed");
  run_campaign(sequential_options(resumed, 8, 2), synthetic_trial);
  std::istringstream lines(read_text_file(resumed + "/trials.jsonl"));
  std::string line, kept;
  for (int count = 0; count < 10 && std::getline(lines, line); ++count) kept += line + "\n";
  std::ofstream(resumed + "/trials.jsonl") << kept;
  run_campaign(sequential_options(resumed, 8, 2), synthetic_trial);
  EXPECT_EQ(read_text_file(resumed + "/summary.json"),
            read_text_file(directory.file("clean/summary.json")));
}

// A trial that throws is recorded as an error, not fatal: the campaign finishes the others,
// lists it in summary.json with its message, counts only the finished trials' verdicts, and a
// resume keeps the errored trial as recorded.
TEST(CampaignRunner, AThrowingTrialIsRecordedAndTheCampaignGoesOn) {
  testing::TempDir directory;
  const std::string output = directory.file("out");
  auto throwing = [](uint64_t index) {
    if (index == 7) throw std::runtime_error("simulator diverged");
    return synthetic_trial(index);
  };
  const CampaignSummary summary = run_campaign(fixed_options(output, 10, 1), throwing);
  ASSERT_EQ(summary.errors.size(), 1u);
  EXPECT_EQ(summary.errors[0].index, 7u);
  EXPECT_EQ(summary.errors[0].message, "simulator diverged");
  EXPECT_NE(summary.BriefReport().find("1 trial threw"), std::string::npos)
      << summary.BriefReport();
  EXPECT_NE(summary.BriefReport().find("trial 7: simulator diverged"), std::string::npos);
  for (const PropertyEstimate& estimate : summary.properties)
    EXPECT_EQ(estimate.trials, 9u) << estimate.property;
  const auto records = recover_trial_log(output + "/trials.jsonl");
  ASSERT_EQ(records.size(), 10u);
  EXPECT_TRUE(is_error(records[7].outcome));
  EXPECT_EQ(records[7].outcome.details["error"], "simulator diverged");
  const nlohmann::json written = nlohmann::json::parse(read_text_file(output + "/summary.json"));
  EXPECT_EQ(written["errored_trials"], 1);
  EXPECT_EQ(written["errors"][0]["trial"], 7);
  // A resume runs nothing again and gives the same summary.
  std::atomic<size_t> calls = 0;
  const CampaignSummary resumed = run_campaign(fixed_options(output, 10, 1), [&](uint64_t index) {
    ++calls;
    return synthetic_trial(index);
  });
  EXPECT_EQ(calls, 0u);
  EXPECT_EQ(resumed.errors.size(), 1u);
  EXPECT_EQ(read_text_file(output + "/summary.json"), written.dump(2) + "\n");
}

// Hands every batch's trials back in reverse order, each through its trials.jsonl line, as the
// MPI executor does with other ranks' trials.
class ReversingExecutor final : public TrialExecutor {
 public:
  void run(const std::vector<uint64_t>& indices, const Finished& finished) override {
    for (auto index = indices.rbegin(); index != indices.rend(); ++index) {
      TrialRecord record{*index, synthetic_trial(*index), 0.001};
      finished(trial_record_from_json(nlohmann::json::parse(to_json(record).dump())));
    }
    batches.push_back(indices.size());
  }
  std::vector<size_t> batches;
};

TEST(CampaignRunner, AnyExecutorGivesTheSameSummary) {
  testing::TempDir directory;
  run_campaign(fixed_options(directory.file("threads"), 60, 2), synthetic_trial);
  ReversingExecutor reversing;
  run_campaign(fixed_options(directory.file("reversed"), 60, 2), reversing);
  EXPECT_EQ(reversing.batches, std::vector<size_t>{60});
  EXPECT_EQ(read_text_file(directory.file("threads/summary.json")),
            read_text_file(directory.file("reversed/summary.json")));

  run_campaign(sequential_options(directory.file("sequential_threads"), 8, 2), synthetic_trial);
  ReversingExecutor sequential;
  const CampaignSummary summary =
      run_campaign(sequential_options(directory.file("sequential_reversed"), 8, 2), sequential);
  // A decision within the budget, reached batch by batch.
  EXPECT_NE(summary.sequential->decision, SequentialDecision::continue_testing);
  EXPECT_EQ(sequential.batches.size(), (summary.trials + 7) / 8);
  EXPECT_EQ(read_text_file(directory.file("sequential_threads/summary.json")),
            read_text_file(directory.file("sequential_reversed/summary.json")));
}

TEST(CampaignRunner, ReportsPlanProgressAndATable) {
  testing::TempDir directory;
  CampaignOptions options = fixed_options(directory.file("out"), 20, 1);
  std::ostringstream progress;
  options.show_progress = true;
  options.progress_stream = &progress;
  CampaignSummary summary = run_campaign(options, synthetic_trial);
  EXPECT_EQ(progress.str().substr(0, 51), "campaign 'synthetic-seed-42': 20 trials, 0 already ");
  EXPECT_NE(progress.str().find("20/20 trials"), std::string::npos);
  const std::string report = summary.BriefReport();
  EXPECT_NE(report.find("property    successes/trials  estimate  interval"), std::string::npos);
  char row[128];
  std::snprintf(row, sizeof row, "[%.4f, %.4f]", summary.properties[1].interval.lower,
                summary.properties[1].interval.upper);
  EXPECT_NE(report.find(row), std::string::npos);
}

// grasp_held holds in about 80 % of trials: over 200 trials its interval lies well above 0.5 and
// well below 0.95; "never_reported" is a verdict no trial gives.
TEST(CampaignRunner, JudgesRequirementsOnTheFinalEstimates) {
  testing::TempDir directory;
  CampaignOptions options = fixed_options(directory.file("judged"), 200, 2);
  options.requirements = {
      {"grasp_held", 0.5}, {"grasp_held", 0.95}, {"never_reported", 0.9}, {"no_drop", 0.97}};
  const CampaignSummary summary = run_campaign(options, synthetic_trial);
  ASSERT_EQ(summary.requirements.size(), 4u);
  const PropertyEstimate& held = summary.properties[0];
  ASSERT_EQ(held.property, "grasp_held");
  EXPECT_EQ(summary.requirements[0].verdict, RequirementVerdict::met);
  EXPECT_EQ(summary.requirements[0].interval.lower, held.interval.lower);
  EXPECT_EQ(summary.requirements[1].verdict, RequirementVerdict::violated);
  EXPECT_EQ(summary.requirements[2].verdict, RequirementVerdict::undecided);
  EXPECT_EQ(summary.requirements[2].trials, 0u);
  const nlohmann::json written =
      nlohmann::json::parse(read_text_file(directory.file("judged/summary.json")));
  ASSERT_EQ(written["requirements"].size(), 4u);
  EXPECT_EQ(written["requirements"][0]["verdict"], "met");
  EXPECT_EQ(written["requirements"][1]["property"], "grasp_held");
  EXPECT_EQ(written["requirements"][1]["at_least"], 0.95);
  EXPECT_EQ(written["requirements"][1]["verdict"], "violated");
  EXPECT_EQ(written["requirements"][2]["trials_to_decide"], nullptr);
  const std::string report = summary.BriefReport();
  EXPECT_NE(report.find("grasp_held >= 0.95"), std::string::npos) << report;
  EXPECT_NE(report.find("undecided (no trial reported it)"), std::string::npos) << report;
  EXPECT_NE(report.find("Requirements: 1 met, 1 violated, 2 undecided"), std::string::npos)
      << report;
  // The same trials without requirements: the summary is what it was before requirements
  // existed, with no "requirements" key, and equal apart from that key.
  const CampaignSummary plain =
      run_campaign(fixed_options(directory.file("plain"), 200, 2), synthetic_trial);
  nlohmann::json without = written;
  without.erase("requirements");
  EXPECT_EQ(nlohmann::json::parse(read_text_file(directory.file("plain/summary.json"))), without);
  EXPECT_EQ(plain.BriefReport().find("Requirements"), std::string::npos);
  options.requirements = {{"grasp_held", 1.5}};
  EXPECT_THROW(plan_campaign(options), std::invalid_argument);
}

}  // namespace
}  // namespace handover
