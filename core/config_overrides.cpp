#include "core/config_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <sstream>

#include "core/config.hpp"
#include "core/error.hpp"

namespace handover {
namespace {

bool is_number(const YAML::Node& node) {
  double value = 0.0;
  return node.IsScalar() && YAML::convert<double>::decode(node, value);
}

// True when every leaf under `node` is a number (a number, or a list or mapping of them).
bool holds_numbers(const YAML::Node& node) {
  if (node.IsScalar()) return is_number(node);
  if ((!node.IsSequence() && !node.IsMap()) || node.size() == 0) return false;
  for (const auto& entry : node)
    if (!holds_numbers(node.IsMap() ? entry.second : entry)) return false;
  return true;
}

void collect_fields(const YAML::Node& node, const std::string& path,
                    std::vector<std::string>& fields) {
  if (node.IsMap()) {
    for (const auto& entry : node)
      if (entry.first.IsScalar())
        collect_fields(entry.second,
                       path.empty() ? entry.first.Scalar() : path + "." + entry.first.Scalar(),
                       fields);
  } else if (holds_numbers(node)) {
    fields.push_back(path);
  }
}

// A number's text and where it starts in the file.
struct NumberText {
  size_t position = 0;
  std::string text;
  double value = 0.0;
};

// Each number under `node` (kept as text and position: YAML::Node's assignment writes into the
// tree, so nodes must not be sorted or assigned).
void collect_numbers(const YAML::Node& node, std::vector<NumberText>& numbers) {
  if (node.IsScalar())
    return numbers.push_back(
        {static_cast<size_t>(node.Mark().pos), node.Scalar(), node.as<double>()});
  for (const auto& entry : node) collect_numbers(node.IsMap() ? entry.second : entry, numbers);
}

YAML::Node parse(const std::string& text, const std::string& name) {
  ConfigMap::load_text(text, name);  // malformed YAML, a root that is no mapping: its messages
  return YAML::Load(text);
}

std::string format_exactly(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::string apply(const std::string& text, const std::string& name, const NumberOverride& o) {
  const YAML::Node root = parse(text, name);
  YAML::Node node = root;
  std::string rest = o.field;
  while (node.IsMap() && !rest.empty()) {
    const size_t dot = rest.find('.');
    node.reset(node[rest.substr(0, dot)]);  // rebinds; operator= would write into the tree
    rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
  }
  std::vector<NumberText> numbers;
  if (rest.empty() && node.IsDefined() && holds_numbers(node)) collect_numbers(node, numbers);
  // Plain numbers only: a quoted one, or one whose text is not where its mark says, is refused.
  const bool in_place = std::all_of(numbers.begin(), numbers.end(), [&](const NumberText& n) {
    return text.compare(n.position, n.text.size(), n.text) == 0;
  });
  if (numbers.empty() || !in_place) {
    std::string known;
    for (const std::string& field : number_fields(text, name))
      known += (known.empty() ? "" : ", ") + field;
    throw InputError(name, 0, o.field,
                     std::string("no number here to ") + (o.scale ? "scale" : "set") +
                         "; the numbers of this file: " + known);
  }
  // From the end, so the earlier positions stay valid.
  std::sort(numbers.begin(), numbers.end(),
            [](const NumberText& a, const NumberText& b) { return a.position > b.position; });
  std::string out = text;
  for (const NumberText& n : numbers) {
    const double value = o.scale ? n.value * o.value : o.value;
    out.replace(n.position, n.text.size(), format_exactly(value));
  }
  return out;
}

}  // namespace

std::string override_numbers(const std::string& text, const std::string& name,
                             const std::vector<NumberOverride>& overrides) {
  std::string out = text;
  for (const NumberOverride& o : overrides) out = apply(out, name, o);
  return out;
}

std::vector<std::string> number_fields(const std::string& text, const std::string& name) {
  std::vector<std::string> fields;
  collect_fields(parse(text, name), "", fields);
  return fields;
}

}  // namespace handover
