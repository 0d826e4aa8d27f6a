#pragma once
// A config struct's YAML form, declared once. Each field names its key (whose suffix is its unit:
// `closing_time_s`, `stiffness_N_per_m`), its member, its allowed range, and whether it may be
// left out; a field left out keeps the struct's own initialiser, so the default lives in one
// place. `read` maps a mapping onto the struct through ConfigMap (type, range, file and line in
// every error) and then rejects every key no field read; `fields` describes the schema for the
// configuration reference (docs/configuration.md).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "core/text_file.hpp"

namespace handover {

enum class Presence { kRequired, kOptional };

// One key of a schema as the reference shows it.
struct FieldDescription {
  std::string key;
  std::string type;           // number, whole number, true/false, text, list of 3 numbers, ...
  std::string unit;           // from the key's suffix; empty when dimensionless
  std::string allowed;        // the range, or the names a choice allows
  std::string default_value;  // empty when required
  bool required = false;
  std::vector<FieldDescription> fields;  // a section's own fields; with no key, flattened
};

// The unit a key's suffix names ("N_per_m" → "N/m", "N2_s" → "N²·s"), empty when it names none.
std::string unit_of_key(const std::string& key);

// A field description for custom fields: its key, what it holds, and whether it must be given.
inline FieldDescription describe_field(std::string key, std::string type, Presence presence,
                                       std::string allowed = "") {
  FieldDescription d;
  d.unit = unit_of_key(key);
  d.key = std::move(key);
  d.type = std::move(type);
  d.allowed = std::move(allowed);
  d.required = presence == Presence::kRequired;
  return d;
}

// A schema's fields as a Markdown table, one row per key, nested keys dotted.
std::string markdown_table(const std::vector<FieldDescription>& fields);

// A value as the reference shows a default.
std::string describe_value(double value);
std::string describe_value(const std::vector<double>& values);

template <class T>
class ConfigSchema {
 public:
  struct Field {
    using Reader = std::function<void(const ConfigMap&, T&)>;
    using Shower = std::function<std::string(const T&)>;
    Field(FieldDescription d, Reader r, Shower s = {})
        : description(std::move(d)), read(std::move(r)), show(std::move(s)) {}
    FieldDescription description;
    Reader read;
    Shower show;  // the value as a default, for optional fields
  };
  // Checks across fields after every field was read; throw map.error(key, ...) to blame a key.
  using Check = std::function<void(const ConfigMap&, const T&)>;

  ConfigSchema(std::initializer_list<Field> fields, Check check = {})
      : fields_(fields), check_(std::move(check)) {}

  // Reads `map` onto `value`: the fields present overwrite, the others keep `value`'s.
  void read_into(const ConfigMap& map, T& value) const {
    read_fields(map, value);
    map.reject_unknown_keys();
  }
  // The same without rejecting other keys: for a struct whose keys sit in its parent's mapping.
  void read_fields(const ConfigMap& map, T& value) const {
    for (const Field& field : fields_) field.read(map, value);
    if (check_) check_(map, value);
  }
  T read(const ConfigMap& map) const {
    T value{};
    read_into(map, value);
    return value;
  }

  // The fields, with the defaults of a value-initialised T.
  std::vector<FieldDescription> fields() const {
    const T defaults{};
    std::vector<FieldDescription> result;
    for (const Field& field : fields_) {
      FieldDescription description = field.description;
      if (!description.required && field.show) description.default_value = field.show(defaults);
      result.push_back(std::move(description));
    }
    return result;
  }

 private:
  std::vector<Field> fields_;
  Check check_;
};

namespace config_schema_detail {

template <class V>
struct FixedVector : std::false_type {};
template <int N>
struct FixedVector<Eigen::Matrix<double, N, 1>> : std::bool_constant<(N > 0)> {
  static constexpr int size = N;
};

template <class V>
struct Optional : std::false_type {
  using type = V;
};
template <class V>
struct Optional<std::optional<V>> : std::true_type {
  using type = V;
};

template <class V>
constexpr const char* type_name() {
  if constexpr (std::is_same_v<V, double>) return "number";
  if constexpr (std::is_integral_v<V> && !std::is_same_v<V, bool>) return "whole number";
  if constexpr (std::is_same_v<V, bool>) return "true/false";
  if constexpr (std::is_same_v<V, std::string>) return "text";
  if constexpr (FixedVector<V>::value)
    return FixedVector<V>::size == 3 ? "list of 3 numbers" : "list of 4 numbers";
  if constexpr (std::is_same_v<V, std::vector<double>>) return "list of numbers";
  if constexpr (std::is_same_v<V, std::vector<std::string>>) return "list of names";
}

template <class V>
V read_value(const ConfigMap& map, const std::string& key, Range range) {
  if constexpr (std::is_same_v<V, double>) return map.number(key, range);
  if constexpr (std::is_same_v<V, bool>) return map.boolean(key);
  if constexpr (std::is_integral_v<V> && !std::is_same_v<V, bool>)
    return static_cast<V>(map.whole_number(key, range));
  if constexpr (std::is_same_v<V, std::string>) return map.text(key);
  if constexpr (FixedVector<V>::value) {
    const std::vector<double> values = map.numbers(key, FixedVector<V>::size, range);
    return Eigen::Map<const V>(values.data());
  }
  if constexpr (std::is_same_v<V, std::vector<double>>) return map.numbers(key, 0, range);
  if constexpr (std::is_same_v<V, std::vector<std::string>>) return map.text_list(key);
}

template <class V>
std::string show_value(const V& value) {
  if constexpr (std::is_same_v<V, bool>) return value ? "true" : "false";
  if constexpr (std::is_integral_v<V> && !std::is_same_v<V, bool>) return std::to_string(value);
  if constexpr (std::is_floating_point_v<V>) return describe_value(value);
  if constexpr (std::is_same_v<V, std::string>) return value.empty() ? "\"\"" : value;
  if constexpr (FixedVector<V>::value)
    return describe_value(std::vector<double>(value.data(), value.data() + value.size()));
  if constexpr (std::is_same_v<V, std::vector<double>>) return describe_value(value);
  if constexpr (std::is_same_v<V, std::vector<std::string>>) {
    std::string text = "[";
    for (const std::string& name : value) text += (text.size() > 1 ? ", " : "") + name;
    return text + "]";
  }
}

template <class V>
FieldDescription describe(const std::string& key, Presence presence, Range range) {
  FieldDescription d;
  d.key = key;
  d.type = type_name<V>();
  if constexpr (!std::is_same_v<V, bool> && !std::is_same_v<V, std::string> &&
                !std::is_same_v<V, std::vector<std::string>>) {
    d.unit = unit_of_key(key);
    if (std::isfinite(range.min) || std::isfinite(range.max)) d.allowed = describe_range(range);
  }
  d.required = presence == Presence::kRequired;
  return d;
}

}  // namespace config_schema_detail

// A value member: a number, whole number, true/false, text, fixed-size vector or list. A
// std::optional member is optional and stays empty when its key is absent.
template <class T, class V>
typename ConfigSchema<T>::Field field(const std::string& key, V T::*member,
                                      Presence presence = Presence::kRequired, Range range = {}) {
  using namespace config_schema_detail;
  using Value = typename Optional<V>::type;
  if constexpr (Optional<V>::value) presence = Presence::kOptional;
  return {describe<Value>(key, presence, range),
          [key, member, presence, range](const ConfigMap& map, T& value) {
            if (presence == Presence::kOptional && !map.has(key)) return;
            value.*member = read_value<Value>(map, key, range);
          },
          [member](const T& value) -> std::string {
            if constexpr (Optional<V>::value)
              return value.*member ? show_value(*(value.*member)) : "none";
            else
              return show_value(value.*member);
          }};
}
template <class T, class V>
typename ConfigSchema<T>::Field field(const std::string& key, V T::*member, Range range) {
  return field(key, member, Presence::kRequired, range);
}

// A value member of a member struct, where the file groups it otherwise than the struct does.
template <class T, class U, class V>
typename ConfigSchema<T>::Field field(const std::string& key, U T::*outer, V U::*inner,
                                      Presence presence = Presence::kRequired, Range range = {}) {
  using namespace config_schema_detail;
  return {describe<V>(key, presence, range),
          [key, outer, inner, presence, range](const ConfigMap& map, T& value) {
            if (presence == Presence::kOptional && !map.has(key)) return;
            (value.*outer).*inner = read_value<V>(map, key, range);
          },
          [outer, inner](const T& value) { return show_value((value.*outer).*inner); }};
}
template <class T, class U, class V>
typename ConfigSchema<T>::Field field(const std::string& key, U T::*outer, V U::*inner,
                                      Range range) {
  return field(key, outer, inner, Presence::kRequired, range);
}

// [low, high] with low <= high, both in `range`, into two members.
template <class T>
typename ConfigSchema<T>::Field interval(const std::string& key, double T::*low, double T::*high,
                                         Range range = {}) {
  FieldDescription d = config_schema_detail::describe<double>(key, Presence::kRequired, range);
  d.type = "[low, high]";
  return {d,
          [key, low, high, range](const ConfigMap& map, T& value) {
            const std::vector<double> bounds = map.numbers(key, 2, range);
            if (bounds[0] > bounds[1]) throw map.error(key, "must be [low, high] with low <= high");
            value.*low = bounds[0];
            value.*high = bounds[1];
          },
          [low, high](const T& value) {
            return describe_value({value.*low, value.*high});
          }};
}

// One of a few names, each standing for a value (an enum).
template <class T, class V>
typename ConfigSchema<T>::Field choice(const std::string& key, V T::*member,
                                       std::vector<std::pair<std::string, V>> names,
                                       Presence presence = Presence::kRequired) {
  FieldDescription d = describe_field(key, "name", presence);
  for (const auto& [name, unused] : names) d.allowed += (d.allowed.empty() ? "" : ", ") + name;
  return {d,
          [key, member, names, presence, allowed = d.allowed](const ConfigMap& map, T& value) {
            if (presence == Presence::kOptional && !map.has(key)) return;
            const std::string written = map.text(key);
            for (const auto& [name, meaning] : names)
              if (name == written) {
                value.*member = meaning;
                return;
              }
            throw map.error(key, "unknown " + key + " '" + written + "'; expected " + allowed);
          },
          [member, names](const T& value) {
            for (const auto& [name, meaning] : names)
              if (meaning == value.*member) return name;
            return std::string();
          }};
}

// A nested mapping read by its own schema; a std::optional member is optional.
template <class T, class U>
typename ConfigSchema<T>::Field section(
    const std::string& key, U T::*member,
    const ConfigSchema<typename config_schema_detail::Optional<U>::type>& schema,
    Presence presence = Presence::kRequired) {
  if constexpr (config_schema_detail::Optional<U>::value) presence = Presence::kOptional;
  FieldDescription d = describe_field(key, "mapping", presence);
  d.fields = schema.fields();
  return {d, [key, member, &schema, presence](const ConfigMap& map, T& value) {
            if (presence == Presence::kOptional && !map.has(key)) return;
            if constexpr (config_schema_detail::Optional<U>::value)
              value.*member = schema.read(map.map(key));
            else
              schema.read_into(map.map(key), value.*member);
          }};
}

// A member struct whose keys are written in this mapping itself, beside this struct's own (its
// description has no key of its own, only the member's fields).
template <class T, class U>
typename ConfigSchema<T>::Field flattened(U T::*member, const ConfigSchema<U>& schema) {
  FieldDescription d;
  d.fields = schema.fields();
  return {d, [member, &schema](const ConfigMap& map, T& value) {
            schema.read_fields(map, value.*member);
          }};
}

// A nested mapping whose keys fill members of this same struct: a grouping in the file only.
template <class T>
typename ConfigSchema<T>::Field group(const std::string& key, const ConfigSchema<T>& schema,
                                      Presence presence = Presence::kRequired) {
  FieldDescription d = describe_field(key, "mapping", presence);
  d.fields = schema.fields();
  return {d, [key, &schema, presence](const ConfigMap& map, T& value) {
            if (presence == Presence::kOptional && !map.has(key)) return;
            schema.read_into(map.map(key), value);
          }};
}

// A mapping from names the file chooses to entries read by `schema`, kept in a std::map.
template <class T, class U>
typename ConfigSchema<T>::Field named_entries(const std::string& key,
                                              std::map<std::string, U> T::*member,
                                              const ConfigSchema<U>& schema,
                                              Presence presence = Presence::kRequired) {
  FieldDescription d = describe_field(key, "{name: mapping}", presence);
  d.fields = schema.fields();
  return {d, [key, member, &schema, presence](const ConfigMap& map, T& value) {
            if (presence == Presence::kOptional && !map.has(key)) return;
            const ConfigMap entries = map.map(key);
            for (const std::string& name : entries.keys())
              (value.*member)[name] = schema.read(entries.map(name));
          }};
}

// A member read from another file, named relative to this one's folder unless absolute.
template <class T, class U>
typename ConfigSchema<T>::Field file_field(const std::string& key, U T::*member,
                                           U (*load)(const std::string& path)) {
  return {describe_field(key, "file", Presence::kRequired),
          [key, member, load](const ConfigMap& map, T& value) {
            value.*member = load(path_beside(map.file(), map.text(key)));
          }};
}

// A field no member holds as written (a path beside the file, a unit converted, a list of
// mappings): `read` reads it from the map; `description` says what it is.
template <class T>
typename ConfigSchema<T>::Field custom(FieldDescription description,
                                       std::function<void(const ConfigMap&, T&)> read) {
  return {std::move(description), std::move(read)};
}

}  // namespace handover
