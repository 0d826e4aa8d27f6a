#pragma once
// Validated reading of YAML configs: every value is checked for type and range, every error
// names the file, line and dotted field path, and keys nobody asked for are rejected.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace handover {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};
inline constexpr Range kPositive{std::numeric_limits<double>::min(),
                                 std::numeric_limits<double>::infinity()};
inline constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity()};
inline constexpr Range kProbability{0.0, 1.0};

class ConfigMap {
 public:
  // Loads a file whose root is a mapping.
  static ConfigMap load_file(const std::string& path);
  // Parses YAML text (for tests and fuzzing); `name` stands for the file in messages.
  static ConfigMap load_text(const std::string& text, const std::string& name);

  bool has(const std::string& key) const;
  bool is_map(const std::string& key) const;  // present and a mapping
  double number(const std::string& key, Range range = {}) const;
  double number_or(const std::string& key, double fallback, Range range = {}) const;
  int integer(const std::string& key, Range range = {}) const;
  int integer_or(const std::string& key, int fallback, Range range = {}) const;
  // A whole number beyond int's range (seeds, counts); exact up to 2^53.
  int64_t whole_number(const std::string& key, Range range = {}) const;
  bool boolean(const std::string& key) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  std::vector<double> numbers(const std::string& key, size_t size, Range range = {}) const;
  std::vector<std::string> text_list(const std::string& key) const;
  Eigen::Vector3d vector3(const std::string& key, Range range = {}) const;
  // A list of rows, each a list of `cols` numbers.
  Eigen::MatrixXd matrix(const std::string& key, int rows, int cols) const;
  ConfigMap map(const std::string& key) const;
  std::vector<ConfigMap> map_list(const std::string& key) const;
  // The keys of this mapping, in file order (for maps keyed by name); a key given twice is an
  // error at its second line.
  std::vector<std::string> keys() const;

  // Throws for the first key that no accessor read.
  void reject_unknown_keys() const;

  // The line of `key` if present, else this map's line (0 when unknown).
  int line(const std::string& key) const;
  // An error at `key` (at line(key)).
  InputError error(const std::string& key, const std::string& message) const;
  const std::string& file() const { return *file_; }
  std::string field(const std::string& key) const;

 private:
  ConfigMap(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);
  YAML::Node required(const std::string& key) const;
  double scalar_number(const YAML::Node& node, const std::string& field, Range range) const;
  int line_of(const YAML::Node& node) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

// Interval notation for a range: "(0, inf)", "[1, 1000]"; kPositive shows as an open 0.
std::string describe_range(const Range& range);

// A YAML document's node tree; malformed YAML throws InputError at `name` and its line.
YAML::Node parse_yaml(const std::string& text, const std::string& name);

// The parsed content of a YAML document as one line: maps with their keys sorted, sequences,
// scalars quoted; comments, layout and key order do not show (what identifies a config).
std::string canonical_yaml(const YAML::Node& node);

}  // namespace handover
