#include "core/config.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "core/edit_distance.hpp"
#include "core/text_file.hpp"

namespace handover {
namespace {

// A mapping key as text; YAML also allows lists and maps as keys, which no config uses.
std::string key_text(const YAML::Node& key, const std::string& file, const std::string& path) {
  if (!key.IsScalar())
    throw InputError(file, key.Mark().is_null() ? 0 : key.Mark().line + 1, path,
                     "expected a name as key, found a list or mapping");
  return key.Scalar();
}

// Near enough to be a typo: one edit in a short key, two in a long one; never for keys of one
// or two letters, where any other key would be one edit away.
bool near(const std::string& a, const std::string& b) {
  const size_t shorter = std::min(a.size(), b.size());
  return shorter >= 3 && edit_distance(a, b) <= (shorter <= 5 ? 1u : 2u);
}

}  // namespace

std::string describe_range(const Range& range) {
  std::ostringstream text;
  if (range.min == kPositive.min)
    text << "(0";
  else
    text << "[" << range.min;
  text << ", " << range.max << (std::isinf(range.max) ? ")" : "]");
  return text.str();
}

ConfigMap::ConfigMap(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

ConfigMap ConfigMap::load_file(const std::string& path) {
  return load_text(read_text_file(path), path);
}

YAML::Node parse_yaml(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
}

ConfigMap ConfigMap::load_text(const std::string& text, const std::string& name) {
  const YAML::Node root = parse_yaml(text, name);
  if (!root.IsMap()) throw InputError(name, 0, "", "expected a YAML mapping at the top level");
  return ConfigMap(root, std::make_shared<const std::string>(name), "");
}

std::string ConfigMap::field(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int ConfigMap::line_of(const YAML::Node& node) const {
  return node.Mark().is_null() ? 0 : node.Mark().line + 1;
}

int ConfigMap::line(const std::string& key) const {
  YAML::Node child = node_[key];
  return child.IsDefined() ? line_of(child) : line_of(node_);
}

InputError ConfigMap::error(const std::string& key, const std::string& message) const {
  // A key that is absent may be misspelt: blame the misspelling's line and name it.
  if (!node_[key].IsDefined())
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) continue;
      const std::string& written = entry.first.Scalar();
      if (written != key && !used_.count(written) && near(written, key))
        return InputError(
            *file_, line_of(entry.first), field(key),
            message + "; found the unknown key '" + written + "': did you mean '" + key + "'?");
    }
  return InputError(*file_, line(key), field(key), message);
}

bool ConfigMap::has(const std::string& key) const {
  used_.insert(key);
  return node_[key].IsDefined() && !node_[key].IsNull();
}

bool ConfigMap::is_map(const std::string& key) const {
  used_.insert(key);
  return node_[key].IsDefined() && node_[key].IsMap();
}

YAML::Node ConfigMap::required(const std::string& key) const {
  used_.insert(key);
  YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) throw error(key, "missing required field");
  return child;
}

double ConfigMap::scalar_number(const YAML::Node& node, const std::string& name,
                                Range range) const {
  if (!node.IsScalar()) throw InputError(*file_, line_of(node), name, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(*file_, line_of(node), name,
                     "expected a number, found '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value))
    throw InputError(*file_, line_of(node), name, "expected a finite number");
  if (value < range.min || value > range.max)
    throw InputError(
        *file_, line_of(node), name,
        "value " + node.Scalar() + " outside the allowed range " + describe_range(range));
  return value;
}

double ConfigMap::number(const std::string& key, Range range) const {
  return scalar_number(required(key), field(key), range);
}

double ConfigMap::number_or(const std::string& key, double fallback, Range range) const {
  return has(key) ? number(key, range) : fallback;
}

int64_t ConfigMap::whole_number(const std::string& key, Range range) const {
  const double value = number(key, range);
  if (value != std::floor(value) || std::abs(value) > 9007199254740992.0)
    throw error(key, "expected a whole number");
  return static_cast<int64_t>(value);
}

int ConfigMap::integer(const std::string& key, Range range) const {
  const int64_t value = whole_number(key, range);
  if (std::abs(value) > 2000000000) throw error(key, "expected a whole number");
  return static_cast<int>(value);
}

int ConfigMap::integer_or(const std::string& key, int fallback, Range range) const {
  return has(key) ? integer(key, range) : fallback;
}

bool ConfigMap::boolean_or(const std::string& key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}

bool ConfigMap::boolean(const std::string& key) const {
  YAML::Node node = required(key);
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    throw error(key, "expected true or false");
  }
}

std::string ConfigMap::text(const std::string& key) const {
  YAML::Node node = required(key);
  if (!node.IsScalar()) throw error(key, "expected a text value");
  return node.Scalar();
}

std::string ConfigMap::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::vector<double> ConfigMap::numbers(const std::string& key, size_t size, Range range) const {
  YAML::Node node = required(key);
  if (!node.IsSequence() || (size > 0 && node.size() != size))
    throw error(key, size > 0 ? "expected a list of " + std::to_string(size) + " numbers"
                              : "expected a list of numbers");
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i)
    values.push_back(scalar_number(node[i], field(key) + "[" + std::to_string(i) + "]", range));
  return values;
}

std::vector<std::string> ConfigMap::text_list(const std::string& key) const {
  YAML::Node node = required(key);
  if (!node.IsSequence()) throw error(key, "expected a list of names");
  std::vector<std::string> values;
  for (size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar())
      throw InputError(*file_, line_of(node[i]), field(key) + "[" + std::to_string(i) + "]",
                       "expected a name");
    values.push_back(node[i].Scalar());
  }
  return values;
}

Eigen::Vector3d ConfigMap::vector3(const std::string& key, Range range) const {
  std::vector<double> values = numbers(key, 3, range);
  return {values[0], values[1], values[2]};
}

Eigen::MatrixXd ConfigMap::matrix(const std::string& key, int rows, int cols) const {
  YAML::Node node = required(key);
  if (!node.IsSequence() || static_cast<int>(node.size()) != rows)
    throw error(
        key, "expected " + std::to_string(rows) + " rows of " + std::to_string(cols) + " numbers");
  Eigen::MatrixXd matrix(rows, cols);
  for (int r = 0; r < rows; ++r) {
    const std::string row_field = field(key) + "[" + std::to_string(r) + "]";
    if (!node[r].IsSequence() || static_cast<int>(node[r].size()) != cols)
      throw InputError(*file_, line_of(node[r]), row_field,
                       "expected a row of " + std::to_string(cols) + " numbers");
    for (int c = 0; c < cols; ++c)
      matrix(r, c) = scalar_number(node[r][c], row_field + "[" + std::to_string(c) + "]", {});
  }
  return matrix;
}

ConfigMap ConfigMap::map(const std::string& key) const {
  YAML::Node node = required(key);
  if (!node.IsMap()) throw error(key, "expected a mapping");
  return ConfigMap(node, file_, field(key));
}

std::vector<ConfigMap> ConfigMap::map_list(const std::string& key) const {
  YAML::Node node = required(key);
  if (!node.IsSequence()) throw error(key, "expected a list");
  std::vector<ConfigMap> items;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string item_field = field(key) + "[" + std::to_string(i) + "]";
    if (!node[i].IsMap())
      throw InputError(*file_, line_of(node[i]), item_field, "expected a mapping");
    items.push_back(ConfigMap(node[i], file_, item_field));
  }
  return items;
}

std::vector<std::string> ConfigMap::keys() const {
  std::vector<std::string> names;
  for (const auto& entry : node_) {
    const std::string key = key_text(entry.first, *file_, path_);
    // yaml-cpp keeps both entries of a repeated key but finds only the first by name.
    if (std::find(names.begin(), names.end(), key) != names.end())
      throw InputError(*file_, line_of(entry.first), field(key),
                       "given twice in this mapping; give each name once");
    names.push_back(key);
    used_.insert(key);
  }
  return names;
}

void ConfigMap::reject_unknown_keys() const {
  for (const auto& entry : node_) {
    const std::string key = key_text(entry.first, *file_, path_);
    if (used_.count(key)) continue;
    std::string suggestion;
    for (const std::string& known : used_)
      if (near(key, known) && (!node_[known].IsDefined() || node_[known].IsNull())) {
        suggestion = "; did you mean '" + known + "'?";
        break;
      }
    throw InputError(*file_, line_of(entry.first), field(key), "unknown key" + suggestion);
  }
}

namespace {

void append_canonical(const YAML::Node& node, std::string& out) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      std::map<std::string, YAML::Node> entries;
      for (const auto& entry : node) entries.emplace(entry.first.Scalar(), entry.second);
      out += '{';
      for (const auto& [key, value] : entries) {
        out += '"' + key + "\":";
        append_canonical(value, out);
        out += ',';
      }
      out += '}';
      return;
    }
    case YAML::NodeType::Sequence:
      out += '[';
      for (const YAML::Node& item : node) {
        append_canonical(item, out);
        out += ',';
      }
      out += ']';
      return;
    case YAML::NodeType::Scalar:
      out += '"' + node.Scalar() + '"';
      return;
    default:
      out += '~';
  }
}

}  // namespace

std::string canonical_yaml(const YAML::Node& node) {
  std::string out;
  append_canonical(node, out);
  return out;
}

}  // namespace handover
