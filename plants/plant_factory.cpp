#include "plants/plant_factory.hpp"

#include <stdexcept>

#include "core/shipped_config.hpp"
#include "core/text_file.hpp"
#include "plants/arm/two_arm_plant.hpp"
#ifdef HANDOVER_WITH_BULLET
#include "plants/bullet/bullet_plant.hpp"
#endif
#include "plants/endpoint/endpoint_plant.hpp"
#include "plants/replay/trace_plant.hpp"

namespace handover {
namespace {

template <class PlantType, class ConfigType>
PlantChoice build(const ConfigMap& root) {
  ConfigType config = ConfigType::read(root);
  const double period = config.sample_period_s;
  return {std::make_unique<PlantType>(std::move(config)), period};
}

}  // namespace

PlantFactory::PlantFactory(std::string name, const std::string& config_path)
    : name_(std::move(name)) {
  if (name_ == "replay") {  // the "config" of a replay is the recorded trace itself
    if (config_path.empty())
      throw std::invalid_argument(
          "the replay plant needs a trace: give it as the plant's config file");
    config_path_ = config_path;
    return;
  }
  if (name_ != "endpoint" && name_ != "arm" && name_ != "bullet")
    throw std::invalid_argument("unknown plant '" + name_ +
                                "'; known: endpoint, arm, bullet, replay");
#ifndef HANDOVER_WITH_BULLET
  if (name_ == "bullet")
    throw std::invalid_argument(
        "this build has no bullet plant: install Bullet (Debian: libbullet-dev "
        "libbullet-extras-dev) and configure with -DHANDOVER_WITH_BULLET=ON");
#endif
  config_path_ = config_path.empty() ? shipped_config("plant_" + name_ + ".yaml") : config_path;
  config_text_ = read_text_file(config_path_);
}

PlantChoice PlantFactory::make(const std::vector<NumberOverride>& overrides) const {
  if (name_ == "replay") {
    if (!overrides.empty())
      throw std::invalid_argument(
          "the replay plant replays a recording: it has no parameters to change");
    auto plant = std::make_unique<TracePlant>(TracePlant::load(config_path_));
    const double period = plant->sample_period_s();
    return {std::move(plant), period};
  }
  const ConfigMap root =
      ConfigMap::load_text(override_numbers(config_text_, config_path_, overrides), config_path_);
  if (name_ == "arm") return build<TwoArmPlant, TwoArmPlantConfig>(root);
#ifdef HANDOVER_WITH_BULLET
  if (name_ == "bullet") {  // samples as its arms' config says
    BulletPlantConfig config = BulletPlantConfig::read(root);
    const double period = config.arms.sample_period_s;
    return {std::make_unique<BulletPlant>(std::move(config)), period};
  }
#endif
  return build<EndpointPlant, EndpointPlantConfig>(root);
}

std::vector<FieldDescription> plant_config_fields(const std::string& plant_name) {
  if (plant_name == "endpoint") return endpoint_plant_config_schema().fields();
  if (plant_name == "arm") return two_arm_plant_config_schema().fields();
#ifdef HANDOVER_WITH_BULLET
  if (plant_name == "bullet") return bullet_plant_config_schema().fields();
#endif
  throw std::invalid_argument("no config schema for plant '" + plant_name + "'");
}

std::string default_task_path(const std::string& plant_name) {
  // The arm plants need a task their arms reach: task.yaml's set points are the endpoint
  // model's, far outside the WAM4s' workspace as task_arm.yaml places them.
  if (plant_name == "arm") return shipped_config("task_arm.yaml");
  if (plant_name == "bullet") return shipped_config("task_bullet.yaml");
  return shipped_config("task.yaml");
}

std::string default_model_path(const std::string& plant_name) {
  return shipped_config(plant_name == "bullet" ? "pha_model_bullet.yaml" : "pha_model.yaml");
}

PlantChoice make_plant(const std::string& name, const std::string& config_path) {
  return PlantFactory(name, config_path).make();
}

}  // namespace handover
