#include "plants/wam_driver/wam_driver_config.hpp"

#include <cmath>

#include "plants/arm/two_arm_plant_config.hpp"

namespace handover {

size_t WamDriverConfig::recorder_capacity(double duration_s) const {
  return static_cast<size_t>(std::ceil((duration_s + 1.0) / control_period_s)) + 1;
}

WamDriverConfig WamDriverConfig::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

WamDriverConfig WamDriverConfig::read(const ConfigMap& root) {
  WamDriverConfig config;
  config.product_manager_config = root.text_or("product_manager_config", "");
  config.wam2 = read_arm_entry(root.map("wam2"));
  config.controller = load_impedance_controller_config(file_beside(root, "controller_file"));
  config.control_period_s = root.number("control_period_s", {1e-4, 0.01});
  config.sample_period_s = root.number("sample_period_s", {1e-3, 10.0});
  if (config.sample_period_s < config.control_period_s)
    throw root.error("sample_period_s", "must not be shorter than control_period_s");
  config.approach_velocity_rad_per_s = root.number("approach_velocity_rad_per_s", {1e-3, 2.0});
  config.approach_acceleration_rad_per_s2 =
      root.number("approach_acceleration_rad_per_s2", {1e-3, 5.0});
  config.hand = root.boolean_or("hand", true);
  config.reading_timeout_s = root.number("reading_timeout_s", {0.01, 60.0});
  root.reject_unknown_keys();
  return config;
}

}  // namespace handover
