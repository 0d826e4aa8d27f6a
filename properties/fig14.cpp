#include "properties/fig14.hpp"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "campaign/campaign_runner.hpp"
#include "campaign/statistics.hpp"
#include "core/csv.hpp"

namespace handover {
namespace {

// What one trial recorded for the table: its details, or one comparison variant's.
const nlohmann::json& trial_result(const TrialRecord& record, std::optional<size_t> variant) {
  const nlohmann::json& details = record.outcome.details;
  if (!variant) return details;
  if (!details.contains("variants") || *variant >= details["variants"].size())
    throw std::invalid_argument("trial " + std::to_string(record.index) +
                                " records no comparison variant " + std::to_string(*variant));
  return details["variants"][*variant];
}

constexpr const char* kMapError = "map_error_percent";

// The scenario a requirement's key names: "" for map_error_percent (every cell).
std::string required_scenario(const std::string& key) {
  return key == kMapError ? "" : key.substr(0, key.rfind('.'));
}

}  // namespace

std::vector<Requirement> read_fig14_requirements(const ConfigMap& root,
                                                 const std::vector<std::string>& scenarios) {
  std::vector<Requirement> requirements = read_requirements(root, {0.0, 100.0});
  const ConfigMap keys = root.map("requirements");
  for (const Requirement& requirement : requirements) {
    const std::string& key = requirement.property;
    const std::string suffix = std::string(".") + kMapError;
    if (key != kMapError && (key.size() <= suffix.size() ||
                             key.compare(key.size() - suffix.size(), suffix.size(), suffix) != 0))
      throw keys.error(key, "unknown requirement '" + key + "'; expected " + kMapError +
                                " (in every cell) or <scenario>." + kMapError +
                                " (in each cell of one scenario)");
    const std::string scenario = required_scenario(key);
    if (!scenario.empty() &&
        std::find(scenarios.begin(), scenarios.end(), scenario) == scenarios.end()) {
      std::string list;
      for (const std::string& name : scenarios) list += (list.empty() ? "" : ", ") + name;
      throw keys.error(key, "unknown scenario '" + scenario + "'; the campaign runs " + list);
    }
  }
  return requirements;
}

std::vector<RequirementResult> judge_fig14_requirements(
    const std::vector<Requirement>& requirements, const Fig14Summary& summary, double confidence) {
  std::vector<RequirementResult> results;
  for (const Requirement& requirement : requirements) {
    const std::string scenario = required_scenario(requirement.property);
    for (const Fig14Cell& cell : summary.cells) {
      if (!scenario.empty() && cell.scenario != scenario) continue;
      Requirement in_cell = requirement;
      in_cell.property = std::string(kMapError) + "[" + cell.scenario + ", " +
                         format_number(cell.mass_kg) + " kg]";
      results.push_back(
          judge_mean_requirement(in_cell, cell.error_percent, confidence, 0.0, 100.0));
    }
  }
  return results;
}

Fig14Summary fig14_from_records(const std::vector<TrialRecord>& records,
                                const Fig14Options& options, std::optional<size_t> variant) {
  Fig14Summary summary;
  for (const std::string& scenario : options.scenarios)
    for (double mass : options.masses_kg) {
      Fig14Cell cell;
      cell.scenario = scenario;
      cell.mass_kg = mass;
      summary.cells.push_back(cell);
    }
  const uint64_t per_cell = static_cast<uint64_t>(options.trials);
  std::vector<const TrialRecord*> ordered(summary.cells.size() * per_cell, nullptr);
  for (const TrialRecord& record : records)
    if (record.index < ordered.size()) ordered[record.index] = &record;
  for (size_t i = 0; i < ordered.size(); ++i) {
    Fig14Cell& cell = summary.cells[i / per_cell];
    if (!ordered[i])
      throw std::invalid_argument("the trial log lacks trial " + std::to_string(i) + " (" +
                                  cell.scenario + ", " + std::to_string(cell.mass_kg) + " kg)");
    const nlohmann::json& details = ordered[i]->outcome.details;
    if (details.value("scenario", "") != cell.scenario ||
        details.value("mass_kg", -1.0) != cell.mass_kg)
      throw std::invalid_argument("trial " + std::to_string(i) + " is not a trial of cell (" +
                                  cell.scenario + ", " + std::to_string(cell.mass_kg) + " kg)");
    const nlohmann::json& r = trial_result(*ordered[i], variant);
    cell.error_percent.push_back(r.at("map_error_percent").get<double>());
    cell.mean_detection_delay_s.push_back(r.at("mean_detection_delay_s").get<double>());
    cell.undetected_transitions += r.at("undetected_transitions").get<int>();
    cell.estimator_seconds += r.value("estimator_seconds", 0.0);
    cell.estimator_steps += r.value("estimator_steps", 0L);
  }
  for (Fig14Cell& cell : summary.cells) {
    // A percentage lies in [0, 100]: the symmetric t interval is cut to it.
    const MeanInterval interval = clip_to_support(
        mean_confidence_interval(cell.error_percent, options.confidence), 0.0, 100.0);
    cell.mean_error_percent = interval.mean;
    cell.interval_low = interval.lower;
    cell.interval_high = interval.upper;
  }
  return summary;
}

std::string map_error_interval_wording(double confidence, bool under_ten_trials) {
  std::ostringstream text;
  text << 100.0 * confidence << " % Student-t interval of the mean, cut to [0, 100] %";
  if (under_ten_trials) text << " (under 10 trials it is wide and often cut)";
  return text.str();
}

void MapErrorByScenario::add(const TrialRecord& record) {
  if (is_error(record.outcome)) return;
  const nlohmann::json& details = record.outcome.details;
  errors_[details.at("scenario").get<std::string>()].add(
      details.at("map_error_percent").get<double>());
}

std::string MapErrorByScenario::report(double confidence) const {
  std::ostringstream text;
  const bool few = std::any_of(errors_.begin(), errors_.end(),
                               [](const auto& scenario) { return scenario.second.count() < 10; });
  text << "MAP mode wrong (% of steps, Fig. 14): mean over trials, "
       << map_error_interval_wording(confidence, few) << "\n";
  for (const auto& [scenario, errors] : errors_) {
    char line[160];
    if (errors.count() < 2) {
      std::snprintf(line, sizeof line, "  %-9s %.2f %% (1 trial)\n", scenario.c_str(),
                    errors.mean());
    } else {
      const MeanInterval m = clip_to_support(errors.interval(confidence), 0.0, 100.0);
      std::snprintf(line, sizeof line, "  %-9s %.2f %% [%.2f, %.2f] (%llu trials)\n",
                    scenario.c_str(), m.mean, m.lower, m.upper,
                    static_cast<unsigned long long>(errors.count()));
    }
    text << line;
  }
  return text.str();
}

std::vector<ScenarioMapError> MapErrorByScenario::scenarios(double confidence) const {
  std::vector<ScenarioMapError> found;
  for (const auto& [scenario, errors] : errors_) {
    ScenarioMapError row{scenario, errors.count(), errors.mean(), std::nullopt};
    if (errors.count() >= 2)
      row.interval = clip_to_support(errors.interval(confidence), 0.0, 100.0);
    found.push_back(row);
  }
  return found;
}

std::vector<EstimatorVariant> comparison_variants(const EstimatorOptions& base) {
  std::vector<EstimatorVariant> variants;
  for (const int k : {1, 5, 20, 100}) {
    EstimatorOptions options = base;
    options.k = k;
    variants.push_back({"kbest k=" + std::to_string(k), "kbest", options});
  }
  variants.push_back(
      {"kbest-merge k=" + std::to_string(base.k) + " h=" + std::to_string(base.merge_history_steps),
       "kbest-merge", base});
  variants.push_back({"imm", "imm", base});
  variants.push_back({"gpb2", "gpb2", base});
  return variants;
}

double Fig14Summary::microseconds_per_step() const {
  double seconds = 0.0;
  long steps = 0;
  for (const Fig14Cell& c : cells) seconds += c.estimator_seconds, steps += c.estimator_steps;
  return steps > 0 ? 1e6 * seconds / static_cast<double>(steps) : 0.0;
}

std::string comparison_table(const std::vector<EstimatorVariant>& variants,
                             const std::vector<Fig14Summary>& summaries) {
  std::vector<std::string> scenarios;
  std::vector<double> masses;
  for (const Fig14Cell& c : summaries.front().cells) {
    if (std::find(masses.begin(), masses.end(), c.mass_kg) == masses.end())
      masses.push_back(c.mass_kg);
    if (std::find(scenarios.begin(), scenarios.end(), c.scenario) == scenarios.end())
      scenarios.push_back(c.scenario);
  }
  std::ostringstream text;
  text << std::fixed;
  for (const std::string& scenario : scenarios) {
    text << "\n"
         << scenario << ": MAP error % / mean detection delay s, per object mass\n\n"
         << "| estimator |";
    for (double m : masses) text << ' ' << std::setprecision(3) << m << " kg |";
    text << " µs/step |\n|---|";
    for (size_t i = 0; i <= masses.size(); ++i) text << "---:|";
    text << '\n';
    for (size_t v = 0; v < variants.size(); ++v) {
      text << "| " << variants[v].label << " |";
      for (double m : masses)
        for (const Fig14Cell& c : summaries[v].cells)
          if (c.scenario == scenario && c.mass_kg == m) {
            double delay = 0.0;
            for (double d : c.mean_detection_delay_s) delay += d;
            delay /= static_cast<double>(c.mean_detection_delay_s.size());
            text << ' ' << std::setprecision(2) << c.mean_error_percent << " / " << delay << " |";
          }
      text << ' ' << std::setprecision(2) << summaries[v].microseconds_per_step() << " |\n";
    }
  }
  return text.str();
}

std::string Fig14Summary::table() const {
  std::vector<double> masses;
  std::vector<std::string> scenarios;
  for (const Fig14Cell& c : cells) {
    if (std::find(masses.begin(), masses.end(), c.mass_kg) == masses.end())
      masses.push_back(c.mass_kg);
    if (std::find(scenarios.begin(), scenarios.end(), c.scenario) == scenarios.end())
      scenarios.push_back(c.scenario);
  }
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << std::left << std::setw(10) << "scenario";
  for (double m : masses) text << std::setw(26) << (std::to_string(m).substr(0, 5) + " kg");
  text << '\n';
  for (const std::string& s : scenarios) {
    text << std::setw(10) << s;
    for (double m : masses)
      for (const Fig14Cell& c : cells)
        if (c.scenario == s && c.mass_kg == m) {
          std::ostringstream cell;
          cell << std::fixed << std::setprecision(2) << c.mean_error_percent << " % ["
               << c.interval_low << ", " << c.interval_high << "]";
          text << std::setw(26) << cell.str();
        }
    text << '\n';
  }
  return text.str();
}

nlohmann::json Fig14Summary::to_json(const Fig14Options& options) const {
  nlohmann::json json;
  json["metric"] = "percentage of steps with MAP mode != true mode";
  json["estimator"] = options.estimator;
  json["k"] = options.estimator_options.k;
  if (options.estimator == "kbest-merge")
    json["merge_history_steps"] = options.estimator_options.merge_history_steps;
  json["trials_per_cell"] = options.trials;
  json["seed"] = options.seed;
  json["confidence"] = options.confidence;
  json["cells"] = nlohmann::json::array();
  for (const Fig14Cell& c : cells) {
    double delay = 0.0;
    for (double d : c.mean_detection_delay_s) delay += d;
    json["cells"].push_back({{"scenario", c.scenario},
                             {"mass_kg", c.mass_kg},
                             {"mean_error_percent", c.mean_error_percent},
                             {"interval", {c.interval_low, c.interval_high}},
                             {"mean_detection_delay_s", delay / c.mean_detection_delay_s.size()},
                             {"undetected_transitions", c.undetected_transitions},

                             {"error_percent_per_trial", c.error_percent}});
  }
  return json;
}

}  // namespace handover
