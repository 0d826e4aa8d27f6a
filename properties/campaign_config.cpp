#include "properties/campaign_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/csv.hpp"
#include "core/task.hpp"
#include "core/text_file.hpp"
#include "plants/plant_factory.hpp"

namespace handover {
namespace {

constexpr const char* kSetPrefix = "plant.";
constexpr const char* kScalePrefix = "plant_scale.";

// A plant parameter must change a number of the plant's config, to values the plant accepts:
// the plant is built at both ends of the distribution's range.
void check_plant_parameter(const PlantFactory& plant, const ConfigMap& parameters,
                           const std::string& name, const Distribution& distribution) {
  for (double value : {distribution.lower(), distribution.upper()}) {
    if (!std::isfinite(value)) continue;
    try {
      plant.make({*plant_override(name, value)});
    } catch (const std::exception& e) {
      throw parameters.error(name, "the " + plant.name() + " plant rejects " + name + " = " +
                                       format_number(value) + ": " + e.what());
    }
  }
}

}  // namespace

std::optional<NumberOverride> plant_override(const std::string& name, double value) {
  for (const char* prefix : {kSetPrefix, kScalePrefix}) {
    const std::string p = prefix;
    if (name.rfind(p, 0) == 0 && name.size() > p.size())
      return NumberOverride{name.substr(p.size()), value, p == kScalePrefix};
  }
  return std::nullopt;
}

const std::vector<ParameterSpec>& campaign_parameters() {
  static const std::vector<ParameterSpec> specs = {
      {"object_mass_kg",
       std::nullopt,
       {0.0, 100.0},
       "mass of the object handed over (known to the estimator)"},
      {"fault.dropout_start_s", std::nullopt, kNonNegative, "start of a sensor dropout"},
      {"fault.dropout_duration_s", 0.0, kNonNegative, "length of a sensor dropout (0: none)"},
      {"fault.glitch_time_s", std::nullopt, kNonNegative, "time of a one-sample encoder glitch"},
      {"fault.glitch_magnitude_m", 0.0, {-1.0, 1.0}, "size of the glitch along z (0: none)"},
      {"fault.command_delay_s", 0.0, {0.0, 10.0}, "the plant acts on each hand command this late"},
  };
  return specs;
}

CampaignConfig CampaignConfig::load(const std::string& path) {
  return parse(read_text_file(path), path);
}

CampaignConfig CampaignConfig::parse(const std::string& text, const std::string& path) {
  CampaignConfig c;
  c.file = path;
  c.text = text;
  const ConfigMap root = ConfigMap::load_text(c.text, path);
  // A file the campaign names, relative to the campaign file; a missing one is blamed on the
  // campaign file's key, not only on the file it could not open.
  auto file_at = [&](const std::string& key, const std::string& written) {
    const std::string resolved = path_beside(path, written);
    if (std::error_code ignored; !std::filesystem::is_regular_file(resolved, ignored)) {
      const std::string directory = std::filesystem::path(path).parent_path().string();
      throw root.error(key, "cannot open '" + resolved + "'" +
                                (std::filesystem::path(written).is_absolute()
                                     ? std::string()
                                     : " ('" + written +
                                           "' is relative to the campaign file's "
                                           "directory, '" +
                                           (directory.empty() ? "." : directory) + "')"));
    }
    return resolved;
  };
  c.name = root.text("name");
  c.seed = static_cast<uint64_t>(root.number_or("seed", 1, {0, 9.007e15}));
  c.plant = root.text_or("plant", c.plant);
  if (root.has("plant_config")) c.plant_config = file_at("plant_config", root.text("plant_config"));
  std::optional<PlantFactory> plant;
  try {
    plant.emplace(c.plant, c.plant_config);
  } catch (const std::invalid_argument& e) {
    throw root.error("plant", e.what());
  }
  c.task = file_at("task", root.text("task"));
  c.model = file_at("model", root.text("model"));
  if (root.has("estimator")) {
    const ConfigMap estimator = root.map("estimator");
    c.estimator = estimator.text_or("name", c.estimator);
    c.k = estimator.integer_or("k", c.k, {1, 100000});
    estimator.reject_unknown_keys();
  }
  c.policy = root.text_or("policy", "");
  if (!c.policy.empty() && !parse_policy(c.policy))
    throw root.error("policy",
                     "unknown policy '" + c.policy + "'; expected scripted or estimate-driven");
  c.scenarios = root.text_list("scenarios");
  if (c.scenarios.empty()) throw root.error("scenarios", "expected at least one scenario");
  if (root.has("parameters")) {
    const ConfigMap parameters = root.map("parameters");
    for (const std::string& name : parameters.keys()) {
      if (const auto o = plant_override(name, 1.0)) {
        // plant.<field> sets a number of the plant's config, plant_scale.<field> scales it.
        Distribution distribution =
            Distribution::read(parameters, name, o->scale ? std::optional(1.0) : std::nullopt,
                               o->scale ? kNonNegative : Range{});
        check_plant_parameter(*plant, parameters, name, distribution);
        c.parameters.emplace(name, std::move(distribution));
        continue;
      }
      const auto& specs = campaign_parameters();
      auto spec = std::find_if(specs.begin(), specs.end(),
                               [&](const ParameterSpec& s) { return s.name == name; });
      if (spec == specs.end()) {
        std::string known;
        for (const ParameterSpec& s : specs) known += s.name + ", ";
        throw parameters.error(name, "unknown parameter '" + name + "'; known: " + known +
                                         kSetPrefix + "<a number of the plant's config>, " +
                                         kScalePrefix + "<the same, scaled>");
      }
      c.parameters.emplace(name, Distribution::read(parameters, name, spec->nominal, spec->range));
    }
  }
  for (const std::string& suite : root.text_list("suites"))
    c.suites.push_back(file_at("suites", suite));
  c.confidence = root.number_or("confidence", c.confidence, {0.5, 0.999999});
  c.trials = static_cast<uint64_t>(root.integer_or("trials", 0, {0, 1e9}));
  c.target_half_width = root.number_or("target_half_width", 0.0, {0.0, 0.5});
  if (root.has("sequential")) {
    const ConfigMap s = root.map("sequential");
    SequentialCampaignOptions sequential;
    sequential.property = s.text("property");
    sequential.test.threshold = s.number("threshold", {0.0, 1.0});
    sequential.test.indifference =
        s.number_or("indifference", sequential.test.indifference, {1e-6, 0.5});
    sequential.test.alpha = s.number_or("alpha", sequential.test.alpha, {1e-9, 0.5});
    sequential.test.beta = s.number_or("beta", sequential.test.beta, {1e-9, 0.5});
    sequential.max_trials = static_cast<uint64_t>(s.integer_or("max_trials", 100000, {1, 1e9}));
    sequential.batch_size = static_cast<uint64_t>(
        s.integer_or("batch_size", static_cast<int>(sequential.batch_size), {1, 1e6}));
    s.reject_unknown_keys();
    c.sequential = sequential;
  }
  const int modes = (c.trials > 0) + (c.target_half_width > 0) + c.sequential.has_value();
  if (modes != 1)
    throw root.error("trials", "give exactly one of trials, target_half_width or sequential");
  if (root.has("requirements")) {
    // Property names are checked against what the suites and the task report when the
    // campaign is built (handover_campaign.cpp), with the file's line.
    c.requirements = read_requirements(root, kProbability);
  }
  c.shrink = root.boolean_or("shrink", c.shrink);
  if (root.has("failure_traces")) {
    const ConfigMap traces = root.map("failure_traces");
    c.failure_traces.worst_per_property = static_cast<size_t>(traces.integer_or(
        "worst_per_property", static_cast<int>(c.failure_traces.worst_per_property), {0, 1e6}));
    if (traces.has("first") && traces.text("first") == "all")
      c.failure_traces.first_failures = std::nullopt;
    else
      c.failure_traces.first_failures = static_cast<size_t>(
          traces.integer_or("first", static_cast<int>(*c.failure_traces.first_failures), {0, 1e9}));
    traces.reject_unknown_keys();
  }
  root.reject_unknown_keys();
  return c;
}

}  // namespace handover
