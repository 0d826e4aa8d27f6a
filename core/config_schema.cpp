#include "core/config_schema.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <set>
#include <sstream>

namespace handover {
namespace {

// The unit symbols a key may end in; a digit after one is its power (m2, s3, N2).
bool is_unit_token(const std::string& token) {
  static const std::set<std::string> kSymbols{"s",   "m",  "N",      "kg",     "rad",
                                              "deg", "Hz", "counts", "percent"};
  std::string symbol = token;
  while (!symbol.empty() && std::isdigit(static_cast<unsigned char>(symbol.back())))
    symbol.pop_back();
  return kSymbols.count(symbol) > 0 && token.size() - symbol.size() <= 1;
}

std::string with_power(const std::string& token) {
  if (token == "percent") return "%";
  const char last = token.back();
  if (last == '2') return token.substr(0, token.size() - 1) + "²";
  if (last == '3') return token.substr(0, token.size() - 1) + "³";
  return token;
}

}  // namespace

std::string unit_of_key(const std::string& key) {
  std::vector<std::string> tokens;
  std::stringstream stream(key);
  for (std::string token; std::getline(stream, token, '_');) tokens.push_back(token);
  // The unit is the longest tail of unit symbols and "per" that starts with a symbol.
  size_t start = tokens.size();
  while (start > 0 && (is_unit_token(tokens[start - 1]) || tokens[start - 1] == "per")) --start;
  while (start < tokens.size() && tokens[start] == "per") ++start;
  if (start == 0 && tokens.size() == 1) return "";  // a key that is only a symbol names no unit
  std::string unit;
  bool first_of_group = true;
  for (size_t i = start; i < tokens.size(); ++i) {
    if (tokens[i] == "per") {
      unit += "/";
      first_of_group = true;
      continue;
    }
    unit += (first_of_group ? "" : "·") + with_power(tokens[i]);
    first_of_group = false;
  }
  return unit;
}

namespace {

void append_rows(const std::vector<FieldDescription>& fields, const std::string& prefix,
                 std::string& out) {
  for (const FieldDescription& f : fields) {
    if (f.key.empty()) {  // flattened: the member's keys sit beside these
      append_rows(f.fields, prefix, out);
      continue;
    }
    const std::string key = prefix + f.key;
    out += "| `" + key + "` | " + f.type + " | " + f.unit + " | " + f.allowed + " | " +
           (f.required ? "required" : f.default_value) + " |\n";
    const bool list = f.type.rfind("list of", 0) == 0;
    append_rows(f.fields,
                key + (f.type == "{name: mapping}" ? ".<name>."
                       : list                      ? "[]."
                                                   : "."),
                out);
  }
}

}  // namespace

std::string markdown_table(const std::vector<FieldDescription>& fields) {
  std::string out = "| key | type | unit | allowed | default |\n|---|---|---|---|---|\n";
  append_rows(fields, "", out);
  return out;
}

std::string describe_value(double value) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
  return std::string(text.data(), end);
}

std::string describe_value(const std::vector<double>& values) {
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i)
    text += (i == 0 ? "" : ", ") + describe_value(values[i]);
  return text + "]";
}

}  // namespace handover
