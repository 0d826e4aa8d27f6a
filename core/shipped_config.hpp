#pragma once
// Where the shipped configs live.
#include <string>

namespace handover {

// Path of a shipped config file: $HANDOVER_CONFIG_DIR if set, else the source tree's configs/.
std::string shipped_config(const std::string& file_name);

}  // namespace handover
