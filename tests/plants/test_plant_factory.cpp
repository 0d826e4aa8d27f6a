#include <gtest/gtest.h>

#include "plants/arm/two_arm_plant.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "plants/plant_factory.hpp"
#include "support/input_error.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

TEST(PlantFactory, BuildsEachPlantByNameFromItsShippedConfig) {
  const PlantChoice endpoint = make_plant("endpoint", "");
  EXPECT_EQ(endpoint.plant->name(), "endpoint");
  EXPECT_EQ(endpoint.sample_period_s, 0.1);
  const PlantChoice arm = make_plant("arm", "");
  EXPECT_EQ(arm.plant->name(), "arm");
  EXPECT_EQ(PlantFactory("arm", "").config_path(), kConfigDir + "/plant_arm.yaml");
  EXPECT_EQ(make_plant("bullet", "").plant->name(), "bullet");
  try {
    make_plant("mujoco", "");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown plant 'mujoco'; known: endpoint, arm, bullet, replay");
  }
  EXPECT_THROW(make_plant("replay", ""), std::invalid_argument);  // a replay needs its trace
}

TEST(PlantFactory, OverridesChangeThePlantsOwnConfig) {
  const PlantFactory endpoint("endpoint", "");
  const auto nominal = dynamic_cast<const EndpointPlant&>(*endpoint.make().plant).config();
  const PlantChoice changed =
      endpoint.make({{"impedance.wam2_mass_kg", 1.5, true},
                     {"unmodelled_effects.coulomb_friction_N", 0.25, false}});
  const auto& config = dynamic_cast<const EndpointPlant&>(*changed.plant).config();
  EXPECT_DOUBLE_EQ(config.impedance.wam2_mass_kg, 1.5 * nominal.impedance.wam2_mass_kg);
  EXPECT_EQ(config.effects.coulomb_friction_N, 0.25);
  EXPECT_EQ(config.impedance.wam1_mass_kg, nominal.impedance.wam1_mass_kg);  // the rest as it was

  const PlantFactory arm("arm", "");
  const PlantChoice quiet = arm.make({{"encoder_noise", 0.0, true}});
  const auto& arm_config = dynamic_cast<const TwoArmPlant&>(*quiet.plant).config();
  EXPECT_EQ(arm_config.noise.position_sigma_m, 0.0);
  EXPECT_EQ(arm_config.noise.velocity_sigma_m_per_s, 0.0);

  // The plant's own validation applies to changed values, and unknown fields are named.
  EXPECT_EQ(testing::input_error_message([&] {
              endpoint.make({{"unmodelled_effects.coulomb_friction_N", -1.0, false}});
            }),
            kConfigDir +
                "/plant_endpoint.yaml:14: field 'unmodelled_effects.coulomb_friction_N': value -1 "
                "outside the allowed range [0, inf)");
  EXPECT_NE(testing::input_error_message([&] {
              endpoint.make({{"impedance.m2", 1.0, false}});
            })
                .find("field 'impedance.m2': no number here to set; the numbers of this file: "
                      "impedance.wam1_mass_kg"),
            std::string::npos);
}

}  // namespace
}  // namespace handover
