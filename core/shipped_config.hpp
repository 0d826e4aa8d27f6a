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

}  // namespace handover
