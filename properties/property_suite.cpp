#include "properties/property_suite.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/config_schema.hpp"
#include "core/error.hpp"
#include "properties/estimate_signals.hpp"
#include "stl/robustness.hpp"

namespace handover {
namespace {

std::string formula_field(std::size_t index) {
  return "properties[" + std::to_string(index) + "].formula";
}

// FormulaError::what() reads "formula:<position>: <message>"; the position is reported apart.
std::string message_of(const FormulaError& error) {
  const std::string text = error.what();
  const std::size_t separator = text.find(": ");
  return separator == std::string::npos ? text : text.substr(separator + 2);
}

InputError formula_input_error(const std::string& file, int line, const std::string& field,
                               const std::string& formula, const FormulaError& error) {
  return InputError(file, line, field,
                    "at position " + std::to_string(error.position()) + " of '" + formula +
                        "': " + message_of(error));
}

const ConfigSchema<Property>& property_schema() {
  using P = Property;
  static const ConfigSchema<P> schema{
      field("name", &P::name),
      field("description", &P::description, Presence::kOptional),
      custom<P>(describe_field("formula", "STL formula", Presence::kRequired, "docs/properties.md"),
                [](const ConfigMap& item, P& property) {
                  property.line = item.line("formula");
                  const std::string text = item.text("formula");
                  try {
                    property.formula = parse_formula(text);
                  } catch (const FormulaError& error) {
                    throw formula_input_error(item.file(), property.line, item.field("formula"),
                                              text, error);
                  }
                }),
      custom<P>(
          describe_field("needs", "list of names", Presence::kOptional, "true_mode, estimates"),
          [](const ConfigMap& item, P& property) {
            if (!item.has("needs")) return;
            for (const std::string& need : item.text_list("needs")) {
              if (need == "true_mode")
                property.needs.push_back(PropertyNeed::true_mode);
              else if (need == "estimates")
                property.needs.push_back(PropertyNeed::estimates);
              else
                throw item.error("needs",
                                 "unknown need '" + need + "'; expected true_mode, estimates");
            }
          }),
  };
  return schema;
}

PropertySuite parse_suite(const ConfigMap& root) {
  PropertySuite suite;
  suite.file = root.file();
  suite.name = root.text("name");
  suite.description = root.text_or("description", "");
  std::set<std::string> names;
  for (const ConfigMap& item : root.map_list("properties")) {
    Property property = property_schema().read(item);
    if (!names.insert(property.name).second)
      throw item.error("name", "duplicate property name '" + property.name + "'");
    suite.properties.push_back(std::move(property));
  }
  root.reject_unknown_keys();
  return suite;
}

bool unknown(int category_index) { return category_index < 0; }

bool has_true_mode(const SignalTable& table) {
  const int mode = table.mode_index("mode");
  return mode >= 0 &&
         std::none_of(table.mode(mode).indices.begin(), table.mode(mode).indices.end(), unknown);
}

constexpr const char* kNoEstimates =
    "the run has none (no est.csv was given and the trace carries no online estimate)";

// Why an estimate signal the table lacks is missing, given where its estimates came from.
std::string why_estimate_signal_missing(const std::string& name, const SignalTable& table,
                                        const std::string& estimates_from) {
  if (table.mode_index("map_mode") < 0)
    return "signal '" + name + "' comes from estimates; " + kNoEstimates;
  std::string reason = "signal '" + name + "' is not in the estimates used (" +
                       (estimates_from.empty() ? std::string("the run's") : estimates_from) + ")";
  if (!name.starts_with("nees") && !name.starts_with("cov_")) return reason;
  if (table.numeric_index("cov_x_x") < 0)
    reason +=
        "; it needs the estimate's covariance, which an est.csv does not carry (the trace's "
        "online estimate does: check without est.csv)";
  if (name.starts_with("nees") && table.numeric_index("true_x") < 0)
    reason += "; it needs WAM2's true state, which the trace does not record";
  return reason;
}

// Why the property cannot be checked on this table, or empty when it can.
std::string reason_not_applicable(const Property& property, const SignalTable& table,
                                  const std::string& estimates_from) {
  for (PropertyNeed need : property.needs) {
    if (need == PropertyNeed::true_mode && !has_true_mode(table))
      return "needs the true mode at every sample; the trace does not have it";
    if (need == PropertyNeed::estimates && table.mode_index("map_mode") < 0)
      return std::string("needs estimates; ") + kNoEstimates;
  }
  for (const FormulaNode& node : property.formula.nodes) {
    if (node.name.empty()) continue;
    const int mode = table.mode_index(node.name);
    if (mode >= 0 &&
        std::all_of(table.mode(mode).indices.begin(), table.mode(mode).indices.end(), unknown))
      return "signal '" + node.name + "' is unknown at every sample";
    if (mode < 0 && table.numeric_index(node.name) < 0 && is_estimate_signal(node.name))
      return why_estimate_signal_missing(node.name, table, estimates_from);
  }
  return "";
}

std::string format_value(const std::optional<double>& value, const char* unit) {
  if (!value) return "-";
  if (std::isinf(*value)) return *value > 0 ? "+inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g%s", *value, unit);
  return text;
}

nlohmann::json json_number(const std::optional<double>& value) {
  if (!value) return nullptr;
  // JSON has no infinity; mode-only formulas have infinite robustness.
  if (std::isinf(*value)) return *value > 0 ? "+inf" : "-inf";
  return *value;
}

}  // namespace

PropertySuite PropertySuite::load_file(const std::string& path) {
  return parse_suite(ConfigMap::load_file(path));
}

PropertySuite PropertySuite::load_text(const std::string& text, const std::string& name) {
  return parse_suite(ConfigMap::load_text(text, name));
}

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::holds:
      return "holds";
    case Verdict::fails:
      return "fails";
    case Verdict::not_applicable:
      return "not applicable";
  }
  return "?";
}

int SuiteSummary::count(Verdict verdict) const {
  return static_cast<int>(
      std::count_if(results.begin(), results.end(),
                    [&](const PropertyResult& r) { return r.verdict == verdict; }));
}

std::string SuiteSummary::BriefReport() const {
  std::size_t name_width = 8;
  for (const PropertyResult& result : results)
    name_width = std::max(name_width, result.name.size());
  char line[512];
  std::string report = "Suite '" + suite_name + "':\n";
  std::snprintf(line, sizeof line, "  %-*s  %-14s  %10s  %s\n", static_cast<int>(name_width),
                "property", "verdict", "robustness", "first violation");
  report += line;
  for (const PropertyResult& result : results) {
    const std::string detail = result.verdict == Verdict::not_applicable
                                   ? "(" + result.reason_not_applicable + ")"
                                   : format_value(result.first_violation_time_s, " s");
    std::snprintf(line, sizeof line, "  %-*s  %-14s  %10s  %s\n", static_cast<int>(name_width),
                  result.name.c_str(), to_string(result.verdict),
                  format_value(result.robustness_at_start, "").c_str(), detail.c_str());
    report += line;
  }
  report += std::to_string(count(Verdict::holds)) + " hold, " +
            std::to_string(count(Verdict::fails)) + " fail, " +
            std::to_string(count(Verdict::not_applicable)) + " not applicable.\n";
  return report;
}

SuiteSummary check_suite(const PropertySuite& suite, const SignalTable& table,
                         const std::string& estimates_from) {
  SuiteSummary summary;
  summary.suite_name = suite.name;
  for (std::size_t i = 0; i < suite.properties.size(); ++i) {
    const Property& property = suite.properties[i];
    PropertyResult result;
    result.name = property.name;
    result.reason_not_applicable = reason_not_applicable(property, table, estimates_from);
    if (result.reason_not_applicable.empty()) {
      Robustness robustness;
      try {
        robustness = evaluate_robustness(property.formula, table);
      } catch (const FormulaError& error) {
        throw formula_input_error(suite.file, property.line, formula_field(i),
                                  property.formula.text, error);
      }
      result.verdict = robustness.verdict ? Verdict::holds : Verdict::fails;
      result.robustness_at_start = robustness.value_at_start;
      result.first_violation_time_s = robustness.first_violation_time_s;
    }
    summary.results.push_back(std::move(result));
  }
  return summary;
}

nlohmann::json to_json(const SuiteSummary& summary) {
  nlohmann::json properties = nlohmann::json::array();
  for (const PropertyResult& result : summary.results) {
    nlohmann::json entry = {{"name", result.name},
                            {"verdict", to_string(result.verdict)},
                            {"robustness_at_start", json_number(result.robustness_at_start)},
                            {"first_violation_time_s", json_number(result.first_violation_time_s)}};
    if (result.verdict == Verdict::not_applicable) entry["reason"] = result.reason_not_applicable;
    properties.push_back(std::move(entry));
  }
  return {{"suite", summary.suite_name},
          {"holds", summary.count(Verdict::holds)},
          {"fails", summary.count(Verdict::fails)},
          {"not_applicable", summary.count(Verdict::not_applicable)},
          {"properties", properties}};
}

}  // namespace handover
