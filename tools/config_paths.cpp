#include "tools/config_paths.hpp"

#include <cstdlib>
#include <stdexcept>

#include "plants/arm/two_arm_plant.hpp"
#include "plants/bullet/bullet_plant.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "plants/replay/trace_plant.hpp"

namespace handover::cli {

std::string shipped_config(const std::string& file_name) {
  const char* directory = std::getenv("HANDOVER_CONFIG_DIR");
  return std::string(directory ? directory : HANDOVER_CONFIG_DIR) + "/" + file_name;
}

PlantChoice make_plant(const std::string& name, const std::string& config_path) {
  if (name == "endpoint") {
    auto config = EndpointPlantConfig::load(
        config_path.empty() ? shipped_config("plant_endpoint.yaml") : config_path);
    const double period = config.sample_period_s;
    return {std::make_unique<EndpointPlant>(std::move(config)), period};
  }
  if (name == "arm") {
    auto config = TwoArmPlantConfig::load(config_path.empty() ? shipped_config("plant_arm.yaml")
                                                              : config_path);
    const double period = config.sample_period_s;
    return {std::make_unique<TwoArmPlant>(std::move(config)), period};
  }
  if (name == "bullet") {
    auto config = BulletPlantConfig::load(
        config_path.empty() ? shipped_config("plant_bullet.yaml") : config_path);
    const double period = config.arms.sample_period_s;
    return {std::make_unique<BulletPlant>(std::move(config)), period};
  }
  if (name == "replay") {  // the "config" of a replay is the recorded trace itself
    if (config_path.empty())
      throw std::invalid_argument("the replay plant needs a trace: give it as the plant's config file");
    auto plant = std::make_unique<TracePlant>(TracePlant::load(config_path));
    const double period = plant->sample_period_s();
    return {std::move(plant), period};
  }
  throw std::invalid_argument("unknown plant '" + name + "'; known: endpoint, arm, bullet, replay");
}

}  // namespace handover::cli
