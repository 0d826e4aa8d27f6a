#pragma once
// A small hand-over campaign whose only fault is a one-sample encoder glitch in the carry phase,
// checked against one bound: WAM2 carrying 2.05 kg sags about 4 cm below its set point, so the
// bound's margin is about 0.1 m − 0.04 m − the glitch's size.
#include <string>

#include "properties/campaign_config.hpp"
#include "support/temp_dir.hpp"

namespace handover::testing {

inline std::string glitch_campaign_text(const std::string& extra = "",
                                        const std::string& magnitude = "[0.3, 0.4]") {
  const std::string configs = HANDOVER_CONFIG_DIR;
  return "name: glitch\nseed: 5\nplant_config: " + configs +
         "/plant_endpoint.yaml\ntask: " + configs + "/task.yaml\nmodel: " + configs +
         "/pha_model.yaml\n" +
         "policy: estimate-driven\nscenarios: [transfer]\n"
         "parameters:\n  object_mass_kg: 2.05\n  fault.glitch_time_s: 40.0\n"
         "  fault.glitch_magnitude_m: {uniform: " +
         magnitude +
         ", nominal: 0.0}\n"
         "suites: [SUITE]\ntrials: 4\n" +
         extra;
}

inline const std::string kGlitchSuite =
    "name: z\nproperties:\n  - name: z_near_setpoint\n"
    "    formula: always[0,60] abs(pos_z - xd2_z) < 0.1\n";

// The campaign `text` (its SUITE replaced by kGlitchSuite's file) loaded from `dir`.
inline CampaignConfig glitch_campaign(const TempDir& dir, std::string text) {
  const std::string suite = dir.write("suite.yaml", kGlitchSuite);
  text.replace(text.find("SUITE"), 5, suite);
  return CampaignConfig::load(dir.write("campaign.yaml", text));
}

}  // namespace handover::testing
