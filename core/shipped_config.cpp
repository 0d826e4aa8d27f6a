#include "core/shipped_config.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace handover {

std::string shipped_data_dir(const std::string& name, const char* environment_variable,
                             const std::string& build_tree_default) {
  if (const char* directory = std::getenv(environment_variable)) return directory;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed =
        program.parent_path().parent_path() / "share" / "handover" / name;
    if (std::filesystem::is_directory(installed, error)) return installed.string();
  }
  return build_tree_default;
}

std::string shipped_config(const std::string& file_name) {
  return shipped_data_dir("configs", "HANDOVER_CONFIG_DIR", HANDOVER_CONFIG_DIR) + "/" + file_name;
}

}  // namespace handover
