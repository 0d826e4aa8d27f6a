#pragma once
// The plants a run may ask for by name (endpoint, arm, bullet, replay), each built from its config
// file, optionally with some of that file's numbers changed first: a campaign's per-trial plant
// parameters apply to every plant this way, with the plant's own validation.
#include <memory>
#include <string>
#include <vector>

#include "core/config_overrides.hpp"
#include "core/config_schema.hpp"
#include "plants/plant.hpp"

namespace handover {

struct PlantChoice {
  std::unique_ptr<Plant> plant;
  double sample_period_s = 0.1;
};

class PlantFactory {
 public:
  // Reads the config once (the shipped one when `config_path` is empty); for "replay" the
  // config is the trace to replay. Throws for an unknown name, listing the known ones.
  PlantFactory(std::string name, const std::string& config_path);

  // The plant, with `overrides` applied to its YAML config before it is read (not for replay,
  // whose config is a recording).
  PlantChoice make(const std::vector<NumberOverride>& overrides = {}) const;

  const std::string& name() const { return name_; }
  const std::string& config_path() const { return config_path_; }

 private:
  std::string name_;
  std::string config_path_;
  std::string config_text_;  // empty for replay
};

// The shipped task a plant runs when none is given: task.yaml, task_arm.yaml or task_bullet.yaml.
std::string default_task_path(const std::string& plant_name);

// The shipped PHA model for a plant: pha_model_bullet.yaml for the Bullet contact plant (the
// grasp offset as a mode-entry state: its grasps keep WAM1's sag), pha_model.yaml (the paper's
// eqs. 4-6, the hands coincide at the grasp) for every other plant.
std::string default_model_path(const std::string& plant_name);

// The keys of a plant's config file (endpoint, arm or bullet), for the configuration reference.
std::vector<FieldDescription> plant_config_fields(const std::string& plant_name);

// PlantFactory(name, config_path).make().
PlantChoice make_plant(const std::string& name, const std::string& config_path);

}  // namespace handover
