#include "plants/wam_driver/wam_driver_config.hpp"

#include <cmath>

#include "core/text_file.hpp"
#include "plants/arm/two_arm_plant_config.hpp"

namespace handover {

size_t WamDriverConfig::recorder_capacity(double duration_s) const {
  return static_cast<size_t>(std::ceil((duration_s + 1.0) / control_period_s)) + 1;
}

WamDriverConfig WamDriverConfig::load(const std::string& path) {
  return read(ConfigMap::load_file(path));
}

const ConfigSchema<WamDriverConfig>& wam_driver_config_schema() {
  using C = WamDriverConfig;
  static const ConfigSchema<C> schema{
      {
          custom<C>(describe_field("product_manager_config", "file", Presence::kOptional),
                    [](const ConfigMap& map, C& config) {
                      const std::string path = map.has("product_manager_config")
                                                   ? map.text("product_manager_config")
                                                   : "";
                      config.product_manager_config =
                          path.empty() ? "" : path_beside(map.file(), path);
                    }),
          section("wam2", &C::wam2, arm_entry_schema()),
          file_field("controller_file", &C::controller, load_impedance_controller_config),
          field("control_period_s", &C::control_period_s, {1e-4, 0.01}),
          field("sample_period_s", &C::sample_period_s, {1e-3, 10.0}),
          field("approach_velocity_rad_per_s", &C::approach_velocity_rad_per_s, {1e-3, 2.0}),
          field("approach_acceleration_rad_per_s2", &C::approach_acceleration_rad_per_s2,
                {1e-3, 5.0}),
          field("hand", &C::hand, Presence::kOptional),
          field("reading_timeout_s", &C::reading_timeout_s, {0.01, 60.0}),
      },
      [](const ConfigMap& map, const C& config) {
        if (config.sample_period_s < config.control_period_s)
          throw map.error("sample_period_s", "must not be shorter than control_period_s");
      }};
  return schema;
}

WamDriverConfig WamDriverConfig::read(const ConfigMap& root) {
  return wam_driver_config_schema().read(root);
}

}  // namespace handover
