#include <gtest/gtest.h>

#include <random>

#include "campaign/campaign_diff.hpp"

namespace handover {
namespace {

// A summary.json of `trials` trials per property, each property holding with its probability.
nlohmann::json synthetic_summary(const std::vector<double>& probabilities, uint64_t trials,
                                 std::mt19937_64& random) {
  nlohmann::json properties = nlohmann::json::object();
  for (size_t i = 0; i < probabilities.size(); ++i) {
    std::binomial_distribution<uint64_t> successes(trials, probabilities[i]);
    properties["p" + std::to_string(i)] = {{"successes", successes(random)}, {"trials", trials}};
  }
  return {{"properties", properties}};
}

// Two campaigns that differ only in their seed: over 400 seeded pairs of 21 properties, the
// chance of any false regression stays at about the nominal 5 % (Holm keeps the family's rate
// at most α; Fisher's test is conservative, so it is below).
TEST(CampaignDiff, SeedPairsRaiseAFalseRegressionAtMostAtTheNominalRate) {
  const std::vector<double> p = {0.955, 0.82,  0.89, 0.69, 0.805, 0.91, 0.83,
                                 0.91,  0.455, 0.94, 0.91, 0.94,  0.96, 1.0,
                                 0.86,  1.0,   0.96, 0.5,  0.99,  0.7,  0.9};
  std::mt19937_64 random(7);
  int alarms = 0;
  constexpr int kPairs = 400;
  for (int pair = 0; pair < kPairs; ++pair) {
    const CampaignDiff diff = diff_campaigns(synthetic_summary(p, 200, random),
                                             synthetic_summary(p, 200, random), {}, 0.95);
    alarms += diff.regressed();
  }
  // Binomial(400, 0.05) exceeds 30 with probability about 0.4 %.
  EXPECT_LE(alarms, 30) << alarms << " of " << kPairs << " seed pairs (seed 7)";
}

// (A seed pair without one of the ≤ 5 % false alarms the test above counts: seed 11 has one.)
TEST(CampaignDiff, FlagsTheOnePropertyThatGotWorse) {
  std::mt19937_64 random(12);
  std::vector<double> p(21, 0.9);
  const nlohmann::json a = synthetic_summary(p, 400, random);
  p[3] = 0.7;
  const CampaignDiff diff = diff_campaigns(a, synthetic_summary(p, 400, random), {}, 0.95);
  ASSERT_TRUE(diff.regressed()) << diff.table();
  for (const ProportionChange& c : diff.properties)
    EXPECT_EQ(c.change == Change::regression, c.property == "p3") << diff.table();
  EXPECT_NE(diff.table().find("REGRESSION"), std::string::npos);
}

TEST(CampaignDiff, IndicatorsAreShownButNeverFlagged) {
  const nlohmann::json a = {{"properties",
                             {{"outcome.unsafe", {{"successes", 0}, {"trials", 400}}},
                              {"task.safe", {{"successes", 400}, {"trials", 400}}}}}};
  const nlohmann::json b = {{"properties",
                             {{"outcome.unsafe", {{"successes", 400}, {"trials", 400}}},
                              {"task.safe", {{"successes", 400}, {"trials", 400}}},
                              {"task.new", {{"successes", 1}, {"trials", 1}}}}}};
  const CampaignDiff diff = diff_campaigns(b, a, {}, 0.95);  // outcome.unsafe: 400 → 0 of 400
  EXPECT_FALSE(diff.regressed()) << diff.table();
  EXPECT_FALSE(diff.properties[0].gated);
  EXPECT_EQ(diff.only_in_a, std::vector<std::string>{"task.new"});
}

TEST(CampaignDiff, ALargerMeanIsARegression) {
  std::mt19937_64 random(5);
  std::normal_distribution<double> error(2.0, 1.0);
  MeanSamples cell{"fig14 transfer", {}, {}};
  for (int i = 0; i < 100; ++i)
    cell.a.push_back(error(random)), cell.b.push_back(error(random) + 1.0);
  const nlohmann::json none = {{"properties", nlohmann::json::object()}};
  const CampaignDiff diff = diff_campaigns(none, none, {cell}, 0.95);
  ASSERT_EQ(diff.means.size(), 1u);
  EXPECT_EQ(diff.means[0].change, Change::regression) << diff.table();
  EXPECT_THROW(diff_campaigns({{"trials", 3}}, none, {}, 0.95), std::invalid_argument);
}

}  // namespace
}  // namespace handover
