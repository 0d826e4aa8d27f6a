#include <gtest/gtest.h>

#include <algorithm>

#include "properties/falsification_report.hpp"
#include "support/glitch_campaign.hpp"

namespace handover {
namespace {

// Glitches of 0 to 0.1 m: the bound fails for the largest ones (above about 0.06 m).
TEST(FalsificationReport, ReportsRatesAndSimulationsOverTheRepetitions) {
  testing::TempDir dir;
  const HandoverCampaign campaign(
      testing::glitch_campaign(dir, testing::glitch_campaign_text("", "[0.0, 0.1]")));
  FalsificationReportOptions options;
  options.properties = {"z.z_near_setpoint"};
  options.repetitions = 4;
  options.search.optimiser = Optimiser::uniform;
  options.search.population = 2;
  options.search.max_evaluations = 12;
  options.search.stop_at_failure = true;
  options.threads = 2;
  const FalsificationReport report = run_falsification_report(campaign, options);
  ASSERT_EQ(report.runs.size(), 4u);
  std::vector<uint64_t> simulations;
  for (size_t r = 0; r < report.runs.size(); ++r) {
    const CampaignFalsification& found = report.runs[r].found;
    EXPECT_EQ(found.seed, options.search.seed + r);  // a seed per repetition
    if (!found.first_failure) continue;
    simulations.push_back(*found.first_failure);
    // The run stopped at the end of the batch of its first failure.
    EXPECT_LE(found.evaluations, *found.first_failure + 1);
    EXPECT_GT(found.parameters.at("fault.glitch_magnitude_m"), 0.05);
    EXPECT_LT(found.robustness, 0.0);
  }
  ASSERT_FALSE(simulations.empty());
  const FalsificationRates rates = report.rates().front();
  EXPECT_EQ(rates.runs, 4u);
  EXPECT_EQ(rates.falsified, simulations.size());
  std::sort(simulations.begin(), simulations.end());
  EXPECT_EQ(rates.min_simulations, simulations.front());
  EXPECT_EQ(rates.max_simulations, simulations.back());
  double sum = 0.0;
  for (uint64_t s : simulations) sum += s;
  EXPECT_DOUBLE_EQ(rates.mean_simulations, sum / simulations.size());
  EXPECT_NE(report.table().find("z.z_near_setpoint"), std::string::npos);
  EXPECT_EQ(report.to_json()["runs"].size(), 4u);
  // The same report again: seeded, whatever thread ran which repetition.
  const FalsificationReport again = run_falsification_report(campaign, options);
  for (size_t r = 0; r < report.runs.size(); ++r)
    EXPECT_EQ(again.runs[r].found.parameters, report.runs[r].found.parameters);
}

TEST(FalsificationReport, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  FalsificationReport report;
  for (uint64_t s : {7, 1, 3, 100}) {
    FalsificationRun run;
    run.found.property = "p";
    run.found.first_failure = s;
    report.runs.push_back(run);
  }
  report.runs.push_back({});  // a run that found nothing
  report.runs.back().found.property = "p";
  const FalsificationRates rates = report.rates().front();
  EXPECT_EQ(rates.runs, 5u);
  EXPECT_EQ(rates.falsified, 4u);
  EXPECT_DOUBLE_EQ(rates.median_simulations, 5.0);
  EXPECT_DOUBLE_EQ(rates.mean_simulations, 111.0 / 4);
  EXPECT_EQ(rates.min_simulations, 1u);
  EXPECT_EQ(rates.max_simulations, 100u);
}

}  // namespace
}  // namespace handover
