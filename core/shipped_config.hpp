#pragma once
// Where the shipped data live: the configs and the plot scripts.
#include <string>

namespace handover {

// A folder of shipped data, `name` being "configs" or "plot": $<environment_variable> if set;
// else share/handover/<name> beside the running program's bin/ folder, when handover is
// installed (so an install tree can be moved); else `build_tree_default`, the source tree's.
std::string shipped_data_dir(const std::string& name, const char* environment_variable,
                             const std::string& build_tree_default);

// Path of a shipped config file: shipped_data_dir("configs", "HANDOVER_CONFIG_DIR", ...) / name.
std::string shipped_config(const std::string& file_name);

// The shipped PHA model for a plant: pha_model_bullet.yaml for the Bullet contact plant (the
// grasp offset as a mode-entry state: its grasps keep WAM1's sag), pha_model.yaml (the paper's
// eqs. 4-6, the hands coincide at the grasp) for every other plant.
std::string shipped_model(const std::string& plant_name);

}  // namespace handover
