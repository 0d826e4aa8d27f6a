#pragma once
// Where the shipped configs live, and the plant a run asked for.
#include <memory>
#include <string>

#include "plants/plant.hpp"

namespace handover::cli {

// Path of a shipped config file: $HANDOVER_CONFIG_DIR if set, else the source tree's configs/.
std::string shipped_config(const std::string& file_name);

struct PlantChoice {
  std::unique_ptr<Plant> plant;
  double sample_period_s = 0.1;
};
// Builds the named plant from its config file (the shipped one when `config_path` is empty);
// for "replay" the config is the trace to replay.
PlantChoice make_plant(const std::string& name, const std::string& config_path);

}  // namespace handover::cli
