#pragma once
// Where the shipped configs live.
#include <string>

namespace handover {

// Path of a shipped config file: $HANDOVER_CONFIG_DIR if set, else the source tree's configs/.
std::string shipped_config(const std::string& file_name);

// The shipped PHA model for a plant: pha_model_bullet.yaml for the Bullet contact plant (the
// grasp offset as a mode-entry state: its grasps keep WAM1's sag), pha_model.yaml (the paper's
// eqs. 4-6, the hands coincide at the grasp) for every other plant.
std::string shipped_model(const std::string& plant_name);

}  // namespace handover
