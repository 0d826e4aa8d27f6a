#include "properties/handover_campaign.hpp"

#include <gtest/gtest.h>

#include "properties/counterexample.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// A small campaign whose only fault is a large one-sample encoder glitch in the carry phase.
std::string campaign_text(const std::string& extra = "") {
  return "name: glitch\nseed: 5\nplant_config: " + kConfigDir + "/plant_endpoint.yaml\ntask: " +
         kConfigDir + "/task.yaml\nmodel: " + kConfigDir + "/pha_model.yaml\n" +
         "policy: estimate-driven\nscenarios: [transfer]\n"
         "parameters:\n  object_mass_kg: 2.05\n  fault.glitch_time_s: 40.0\n"
         "  fault.glitch_magnitude_m: {uniform: [0.3, 0.4], nominal: 0.0}\n"
         "suites: [SUITE]\ntrials: 4\n" + extra;
}

// WAM2 carrying 2.05 kg sags about 4 cm below its set point; 10 cm is far from nominal.
const std::string kSuite =
    "name: z\nproperties:\n  - name: z_near_setpoint\n"
    "    formula: always[0,60] abs(pos_z - xd2_z) < 0.1\n";

CampaignConfig config_from(const testing::TempDir& dir, std::string text) {
  const std::string suite = dir.write("suite.yaml", kSuite);
  text.replace(text.find("SUITE"), 5, suite);
  return CampaignConfig::load(dir.write("campaign.yaml", text));
}

TEST(HandoverCampaign, TrialsAreReproducibleFromTheirIndex) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(dir, campaign_text()));
  EXPECT_EQ(campaign.draw_parameters(2), campaign.draw_parameters(2));
  EXPECT_NE(campaign.draw_parameters(2), campaign.draw_parameters(3));
  const auto a = campaign.run(2, campaign.draw_parameters(2)), b = campaign.run(2, campaign.draw_parameters(2));
  EXPECT_EQ(a.outcome.verdicts, b.outcome.verdicts);
  EXPECT_EQ(a.outcome.details.dump(), b.outcome.details.dump());
}

TEST(HandoverCampaign, ALargeGlitchFailsAndShrinksToASmallerOne) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(dir, campaign_text()));
  const HandoverTrial nominal = campaign.run(0, {{"object_mass_kg", 2.05}, {"fault.glitch_time_s", 40.0},
                                                 {"fault.glitch_magnitude_m", 0.0}});
  EXPECT_TRUE(nominal.outcome.verdicts.at("z.z_near_setpoint"));
  std::vector<TrialRecord> records;
  for (uint64_t i = 0; i < 4; ++i) records.push_back({i, campaign(i, ""), 0.0});
  const auto found = worst_counterexample(campaign, records, true);
  ASSERT_TRUE(found.has_value()) << "a 30 cm glitch must break a 10 cm bound";
  EXPECT_EQ(found->property, "z.z_near_setpoint");
  const double original = found->original.at("fault.glitch_magnitude_m");
  const double minimal = found->minimal.at("fault.glitch_magnitude_m");
  EXPECT_GE(original, 0.3);
  // The smallest glitch that still fails: the 10 cm bound less the 4 cm sag, give or take
  // the bias, offset and noise of the trial.
  EXPECT_GT(minimal, 0.04);
  EXPECT_LT(minimal, 0.08);
  // The minimal case still fails the same property, and the reproduce command names it.
  EXPECT_FALSE(campaign.run(found->trial, found->minimal).outcome.verdicts.at(found->property));
  EXPECT_NE(found->reproduce.find("--trial " + std::to_string(found->trial)), std::string::npos);
}

TEST(HandoverCampaign, RejectsBadCampaignFiles) {
  testing::TempDir dir;
  EXPECT_THROW(config_from(dir, campaign_text("target_half_width: 0.1\n")), InputError);  // two sizes
  EXPECT_THROW(config_from(dir, campaign_text() + "parameters2: {}\n"), InputError);
  std::string unknown = campaign_text();
  unknown.replace(unknown.find("fault.glitch_time_s"), 19, "fault.glitch_when_s");
  try {
    config_from(dir, unknown);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'fault.glitch_when_s'; known: object_mass_kg"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(HandoverCampaign(config_from(dir, campaign_text() + "plant: bullet\n")), InputError);
}

}  // namespace
}  // namespace handover
