#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "campaign/requirement.hpp"

namespace handover {
namespace {

// With no failure in n trials the 95% Clopper-Pearson lower bound is 0.025^(1/n): 0.98778 at
// n = 300, 0.99082 at n = 400; it reaches 0.99 at n = 368 (⌈ln 0.025 / ln 0.99⌉).
TEST(Requirement, NoFailureMeetsAThresholdOnceTheLowerBoundReachesIt) {
  const RequirementResult short_run = judge_requirement({"task.safe", 0.99}, 300, 300, 300, 0.95);
  EXPECT_EQ(short_run.verdict, RequirementVerdict::undecided);
  EXPECT_NEAR(short_run.interval.lower, 0.9877790, 1e-6);
  EXPECT_EQ(short_run.trials_to_decide, 68u);  // 368 − 300
  const RequirementResult long_run = judge_requirement({"task.safe", 0.99}, 400, 400, 400, 0.95);
  EXPECT_EQ(long_run.verdict, RequirementVerdict::met);
  EXPECT_NEAR(long_run.interval.lower, 0.9908202, 1e-6);
  EXPECT_EQ(long_run.trials_to_decide, 0u);
  // "At least": a lower bound equal to the threshold meets it.
  const double lower = std::pow(0.025, 1.0 / 50.0);
  EXPECT_EQ(judge_requirement({"p", lower}, 50, 50, 50, 0.95).verdict, RequirementVerdict::met);
}

// 95 of 100: the published interval is [0.887164, 0.983575].
TEST(Requirement, AnUpperBoundBelowTheThresholdViolatesIt) {
  const RequirementResult violated = judge_requirement({"p", 0.99}, 95, 100, 100, 0.95);
  EXPECT_EQ(violated.verdict, RequirementVerdict::violated);
  EXPECT_NEAR(violated.interval.upper, 0.983575, 1e-5);
  EXPECT_EQ(violated.trials_to_decide, 0u);
  EXPECT_EQ(violated.explanation(0.95),
            "violated: the 95% interval [0.8872, 0.9836] lies below 0.99");
  const RequirementResult undecided = judge_requirement({"p", 0.98}, 95, 100, 100, 0.95);
  EXPECT_EQ(undecided.verdict, RequirementVerdict::undecided);
  ASSERT_TRUE(undecided.trials_to_decide.has_value());
  // At a rate of 0.95 the successes are whole at every 20th n: the answer lies within 20 of
  // the first such n whose interval's upper bound is below 0.98.
  uint64_t scanned = 120;
  while (clopper_pearson_interval(scanned * 19 / 20, scanned, 0.95).upper >= 0.98) scanned += 20;
  const uint64_t n = 100 + *undecided.trials_to_decide;
  EXPECT_LE(n, scanned);
  EXPECT_GT(n + 20, scanned);
  EXPECT_EQ(judge_requirement({"p", 0.85}, 95, 100, 100, 0.95).verdict, RequirementVerdict::met);
}

// "At most" mirrors "at least": 0 of n holding is n of n failing, so the upper bound is
// 1 − 0.025^(1/n): 0.012222 at n = 300 (undecided against 0.01, 68 more as above), 0.009180 at
// 400 (met); 5 of 100 has the lower bound 1 − 0.983575 = 0.016425, above 0.01 (violated).
TEST(Requirement, AtMostMirrorsAtLeast) {
  const Requirement rare{"outcome.unsafe", 0.01, Requirement::Bound::at_most};
  const RequirementResult short_run = judge_requirement(rare, 0, 300, 300, 0.95);
  EXPECT_EQ(short_run.verdict, RequirementVerdict::undecided);
  EXPECT_NEAR(short_run.interval.upper, 1.0 - 0.9877790, 1e-6);
  EXPECT_EQ(short_run.trials_to_decide, 68u);
  const RequirementResult long_run = judge_requirement(rare, 0, 400, 400, 0.95);
  EXPECT_EQ(long_run.verdict, RequirementVerdict::met);
  EXPECT_EQ(long_run.explanation(0.95),
            "met: the 95% interval [0.0000, 0.0092] lies at or below 0.01");
  const RequirementResult violated = judge_requirement(rare, 5, 100, 100, 0.95);
  EXPECT_EQ(violated.verdict, RequirementVerdict::violated);
  EXPECT_NEAR(violated.interval.lower, 1.0 - 0.983575, 1e-5);
  EXPECT_EQ(violated.explanation(0.95),
            "violated: the 95% interval [0.0164, 0.1128] lies above 0.01");
  EXPECT_EQ(violated.name(), "outcome.unsafe <= 0.01");
  EXPECT_EQ(violated.to_json()["at_most"], 0.01);
  EXPECT_FALSE(violated.to_json().contains("at_least"));
}

// A property of one scenario in four: 50 of 200 trials report it. All 50 held; at least 0.95
// is decided at 72 (⌈ln 0.025 / ln 0.95⌉) of its trials, 22 more, so 88 more of the campaign's.
TEST(Requirement, TrialsToDecideCountTheCampaignsTrials) {
  const RequirementResult stuck = judge_requirement({"task.aborts", 0.95}, 50, 50, 200, 0.95);
  EXPECT_EQ(stuck.verdict, RequirementVerdict::undecided);
  EXPECT_EQ(stuck.trials_to_decide, 88u);
  EXPECT_THROW(judge_requirement({"p", 0.5}, 5, 60, 50, 0.95), std::invalid_argument);
}

TEST(Requirement, ARateAtTheThresholdCannotBeDecidedByMoreTrials) {
  const RequirementResult at = judge_requirement({"p", 0.3}, 3, 10, 10, 0.95);
  EXPECT_EQ(at.verdict, RequirementVerdict::undecided);
  EXPECT_FALSE(at.trials_to_decide.has_value());
  EXPECT_EQ(at.explanation(0.95),
            "undecided: the 95% interval [0.0667, 0.6525] holds 0.3; more trials at this rate "
            "cannot decide it");
  // Every trial held and the threshold is 1: no interval's lower bound reaches 1.
  EXPECT_FALSE(judge_requirement({"p", 1.0}, 20, 20, 20, 0.95).trials_to_decide.has_value());
  EXPECT_EQ(judge_requirement({"p", 0.0}, 0, 20, 20, 0.95).verdict, RequirementVerdict::met);
}

TEST(Requirement, APropertyNoTrialReportedIsUndecided) {
  const RequirementResult none = judge_requirement({"task.aborts", 0.9}, 0, 0, 200, 0.95);
  EXPECT_EQ(none.verdict, RequirementVerdict::undecided);
  EXPECT_FALSE(none.trials_to_decide.has_value());
  EXPECT_EQ(none.to_json()["estimate"], nullptr);
  EXPECT_EQ(none.explanation(0.95), "undecided: no trial reported task.aborts");
}

TEST(Requirement, RejectsAThresholdOutsideZeroToOne) {
  EXPECT_THROW(judge_requirement({"p", 1.5}, 1, 2, 2, 0.95), std::invalid_argument);
  EXPECT_THROW(judge_requirement({"p", -0.1}, 1, 2, 2, 0.95), std::invalid_argument);
  EXPECT_THROW(judge_requirement({"p", std::nan("")}, 1, 2, 2, 0.95), std::invalid_argument);
}

TEST(Requirement, SummaryEntryHasTheVerdictAndItsNumbers) {
  const nlohmann::json entry =
      judge_requirement({"task.safe", 0.99}, 300, 300, 300, 0.95).to_json();
  EXPECT_EQ(entry["property"], "task.safe");
  EXPECT_EQ(entry["at_least"], 0.99);
  EXPECT_EQ(entry["estimate"], 1.0);
  EXPECT_NEAR(entry["interval"]["lower"].get<double>(), 0.9877790, 1e-6);
  EXPECT_EQ(entry["interval"]["upper"], 1.0);
  EXPECT_EQ(entry["verdict"], "undecided");
  EXPECT_EQ(entry["trials_to_decide"], 68);
  EXPECT_EQ(entry.size(), 6u);
}

TEST(Requirement, OverallVerdictIsTheWorst) {
  const RequirementResult met = judge_requirement({"a", 0.5}, 90, 100, 100, 0.95);
  const RequirementResult undecided = judge_requirement({"b", 0.9}, 90, 100, 100, 0.95);
  const RequirementResult violated = judge_requirement({"c", 0.99}, 90, 100, 100, 0.95);
  EXPECT_EQ(overall_verdict({}), RequirementVerdict::met);
  EXPECT_EQ(overall_verdict({met}), RequirementVerdict::met);
  EXPECT_EQ(overall_verdict({met, undecided}), RequirementVerdict::undecided);
  EXPECT_EQ(overall_verdict({undecided, violated, met}), RequirementVerdict::violated);
}

// 1, 2, 3, 4, 5: mean 3, s = √2.5; t(0.975; 4) = 2.7764 gives the 95% interval 3 ± 1.9632.
// Within 1 of the mean from n = 13 on (t(0.975; 12) √2.5 / √13 = 0.955; at 12, 1.005).
TEST(Requirement, AMeanIsJudgedOnItsStudentTInterval) {
  const std::vector<double> values = {1, 2, 3, 4, 5};
  const Requirement::Bound at_most = Requirement::Bound::at_most;
  const RequirementResult met = judge_mean_requirement({"e", 5.0, at_most}, values, 0.95, 0, 100);
  EXPECT_EQ(met.verdict, RequirementVerdict::met);
  EXPECT_TRUE(met.of_mean);
  EXPECT_EQ(met.trials, 5u);
  EXPECT_DOUBLE_EQ(met.estimate, 3.0);
  EXPECT_NEAR(met.interval.lower, 1.0367568, 1e-6);
  EXPECT_NEAR(met.interval.upper, 4.9632432, 1e-6);
  EXPECT_EQ(met.trials_to_decide, 0u);
  EXPECT_EQ(judge_mean_requirement({"e", 1.0, at_most}, values, 0.95, 0, 100).verdict,
            RequirementVerdict::violated);
  const RequirementResult open = judge_mean_requirement({"e", 4.0, at_most}, values, 0.95, 0, 100);
  EXPECT_EQ(open.verdict, RequirementVerdict::undecided);
  EXPECT_EQ(open.trials_to_decide, 8u);  // 13 - 5
  EXPECT_EQ(open.explanation(0.95),
            "undecided: the 95% interval [1.04, 4.96] holds 4; about 8 more trials would decide "
            "it at this mean and spread");
  EXPECT_EQ(judge_mean_requirement({"e", 2.0}, values, 0.95, 0, 100).verdict,
            RequirementVerdict::undecided);  // at least 2: the interval reaches below it
}

TEST(Requirement, AMeanIntervalIsCutToTheSupport) {
  // 0, 0, 3: mean 1 ± t(0.975; 2) = 4.30, cut to [0, 5.30]: at least 0 is met.
  const std::vector<double> values = {0, 0, 3};
  const RequirementResult cut = judge_mean_requirement({"e", 0.0}, values, 0.95, 0, 100);
  EXPECT_EQ(cut.interval.lower, 0.0);
  EXPECT_EQ(cut.verdict, RequirementVerdict::met);
  EXPECT_THROW(judge_mean_requirement({"e", 101.0}, values, 0.95, 0, 100), std::invalid_argument);
  // All equal: the interval is the point; decided either way.
  const RequirementResult flat =
      judge_mean_requirement({"e", 2.0, Requirement::Bound::at_most}, {1.5, 1.5}, 0.95, 0, 100);
  EXPECT_EQ(flat.verdict, RequirementVerdict::met);
}

TEST(Requirement, ATableSaysWhatItsVerdictsMean) {
  const std::vector<double> values = {1, 2, 3, 4, 5};
  const std::string table =
      requirements_table({judge_mean_requirement({"e[a, 1 kg]", 4.0, Requirement::Bound::at_most},
                                                 values, 0.95, 0, 100)},
                         0.95);
  EXPECT_NE(table.find("e[a, 1 kg] <= 4      3.00  [1.04, 4.96]      undecided (about 8 more "
                       "trials would decide it at this mean and spread)"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("(met: the 95% interval's upper bound is at most the threshold; violated: "
                       "its lower bound is above it)"),
            std::string::npos)
      << table;
}

TEST(Requirement, ReadsRequirementsInFileOrderWithTheirLines) {
  const ConfigMap root =
      ConfigMap::load_text("requirements:\n  b: {at_most: 40}\n  a: {at_least: 0.5}\n", "c.yaml");
  const std::vector<Requirement> found = read_requirements(root, {0.0, 100.0});
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].property, "b");
  EXPECT_EQ(found[0].bound, Requirement::Bound::at_most);
  EXPECT_EQ(found[0].threshold, 40.0);
  EXPECT_EQ(found[1].property, "a");
  try {
    read_requirements(root, kProbability);
    FAIL() << "40 is no probability";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml:2: field 'requirements.b.at_most'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace handover
