#include "core/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace handover {

std::string read_text_file(const std::string& path) {
  // An ifstream opens a directory without complaint and then reads nothing; say so instead.
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw InputError(path, 0, "", "is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const bool exists = std::filesystem::exists(path, ignored);
    throw InputError(path, 0, "",
                     exists ? "cannot open file for reading (permission denied?)"
                            : "cannot open file for reading: no such file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "read error");
  return text.str();
}

std::string path_beside(const std::string& file, const std::string& relative) {
  const std::filesystem::path path(relative);
  if (path.is_absolute()) return relative;
  return (std::filesystem::path(file).parent_path() / path).lexically_normal().string();
}

}  // namespace handover
