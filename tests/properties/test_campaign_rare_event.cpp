#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"
#include "properties/campaign_rare_event.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// WAM2 carrying 2.05 kg sags about 4 cm below its set point: 10 cm holds without a glitch, and
// a 0.4 m encoder glitch breaks it whenever one comes.
const std::string kSuite =
    "name: z\nproperties:\n  - name: z_near_setpoint\n"
    "    formula: always[0,60] abs(pos_z - xd2_z) < 0.1\n";

CampaignConfig config_from(const testing::TempDir& dir, const std::string& scenarios,
                           const std::string& parameters, const std::string& extra = "") {
  const std::string suite = dir.write("suite.yaml", kSuite);
  return CampaignConfig::load(dir.write(
      "campaign.yaml",
      "name: rare\nseed: 5\nplant_config: " + kConfigDir +
          "/plant_endpoint.yaml\ntask: " + kConfigDir + "/task.yaml\nmodel: " + kConfigDir +
          "/pha_model.yaml\npolicy: estimate-driven\nscenarios: " + scenarios + "\nparameters:\n" +
          parameters + "suites: [" + suite + "]\ntrials: 4\n" + extra));
}

// Through the inputs, points from the inputs' nominal densities give the campaign's own
// distributions.
TEST(CampaignInputs, StandardNormalPointsGiveTheCampaignsDistributions) {
  testing::TempDir dir;
  const CampaignConfig config =
      config_from(dir, "[transfer, stuck]",
                  "  object_mass_kg: {choice: [0.55, 2.05]}\n  fault.glitch_time_s: 40.0\n"
                  "  fault.glitch_magnitude_m: {probability: 0.25, value: {uniform: [0.3, 0.4]}, "
                  "nominal: 0}\n");
  const CampaignInputs inputs(config);
  EXPECT_EQ(inputs.names(),
            (std::vector<std::string>{"scenario", "fault.glitch_magnitude_m.gate",
                                      "fault.glitch_magnitude_m", "object_mass_kg"}));
  EXPECT_EQ(inputs.inputs()[0].categories, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(inputs.inputs()[1].categories, (std::vector<double>{0.25, 0.75}));
  EXPECT_TRUE(inputs.inputs()[2].categories.empty());
  RandomStream stream(17, 0, RandomPurpose::rare_event);
  const int n = 4000;
  int glitches = 0, heavy = 0, stuck = 0;
  double glitch_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    // The nominal: categories by their probabilities, the rest standard normal.
    const std::vector<double> x = {
        stream.uniform(0.0, 1.0) < 0.5 ? 0.0 : 1.0, stream.uniform(0.0, 1.0) < 0.25 ? 0.0 : 1.0,
        stream.normal(0.0, 1.0), stream.uniform(0.0, 1.0) < 0.5 ? 0.0 : 1.0};
    const TrialParameters p = inputs.parameters(x);
    EXPECT_EQ(p.at("fault.glitch_time_s"), 40.0);
    const double glitch = p.at("fault.glitch_magnitude_m");
    EXPECT_EQ(glitch != 0.0, x[1] == 0.0);
    if (glitch != 0.0) {
      EXPECT_GE(glitch, 0.3);
      EXPECT_LT(glitch, 0.4);
      ++glitches;
      glitch_sum += glitch;
    }
    EXPECT_EQ(p.at("object_mass_kg"), x[3] == 0.0 ? 0.55 : 2.05);
    heavy += p.at("object_mass_kg") == 2.05;
    const uint64_t trial = inputs.trial(x, i);
    EXPECT_EQ(trial / 2, static_cast<uint64_t>(i));  // one trial index of its own per sample
    EXPECT_EQ(trial % 2, x[0]);                      // the scenario, index mod 2 as in campaigns
    stuck += trial % 2;
  }
  // Five standard errors of each binomial fraction and of the uniform's mean.
  EXPECT_NEAR(glitches / double(n), 0.25, 5 * std::sqrt(0.25 * 0.75 / n));
  EXPECT_NEAR(heavy / double(n), 0.5, 5 * std::sqrt(0.25 / n));
  EXPECT_NEAR(stuck / double(n), 0.5, 5 * std::sqrt(0.25 / n));
  EXPECT_NEAR(glitch_sum / glitches, 0.35, 5 * 0.1 / std::sqrt(12.0 * glitches));
}

// A glitch that always breaks the bound comes with probability 2 %: the estimate's interval
// holds 0.02, and the fit draws the glitch far more often than the campaign does.
TEST(CampaignRareEvent, EstimatesAKnownFailureProbability) {
  testing::TempDir dir;
  const HandoverCampaign campaign(
      config_from(dir, "[transfer]",
                  "  object_mass_kg: 2.05\n  fault.glitch_time_s: 40.0\n"
                  "  fault.glitch_magnitude_m: {probability: 0.02, value: 0.4, nominal: 0}\n",
                  "rare_event: {samples_per_stage: 40, elite_share: 0.1, final_samples: 60}\n"));
  const CampaignRareEvent found = estimate_failure_probability(campaign, "z.z_near_setpoint", 0);
  EXPECT_EQ(found.inputs, std::vector<std::string>{"fault.glitch_magnitude_m.gate"});
  EXPECT_EQ(found.errored, 0u);
  EXPECT_TRUE(found.summary.reached_failures);
  EXPECT_LE(found.summary.lower, 0.02);
  EXPECT_GE(found.summary.upper, 0.02);
  EXPECT_GT(found.summary.stages.back().density[0].probabilities[0], 0.5);  // the glitch
  EXPECT_EQ(found.to_json()["simulations"], found.summary.simulations);
  EXPECT_THROW(estimate_failure_probability(campaign, "z.no_such_property", 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace handover
