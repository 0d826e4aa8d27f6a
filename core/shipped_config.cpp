#include "core/shipped_config.hpp"

#include <cstdlib>

namespace handover {

std::string shipped_config(const std::string& file_name) {
  const char* directory = std::getenv("HANDOVER_CONFIG_DIR");
  return std::string(directory ? directory : HANDOVER_CONFIG_DIR) + "/" + file_name;
}

std::string shipped_model(const std::string& plant_name) {
  return shipped_config(plant_name == "bullet" ? "pha_model_bullet.yaml" : "pha_model.yaml");
}

}  // namespace handover
