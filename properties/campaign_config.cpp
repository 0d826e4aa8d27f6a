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

namespace {

// A file the campaign names at `key`, relative to the campaign file; a missing one is blamed on
// the campaign file's key, not only on the file it could not open.
std::string file_at(const ConfigMap& root, const std::string& key, const std::string& written) {
  const std::string resolved = path_beside(root.file(), written);
  if (std::error_code ignored; !std::filesystem::is_regular_file(resolved, ignored)) {
    const std::string directory = std::filesystem::path(root.file()).parent_path().string();
    throw root.error(key, "cannot open '" + resolved + "'" +
                              (std::filesystem::path(written).is_absolute()
                                   ? std::string()
                                   : " ('" + written +
                                         "' is relative to the campaign file's "
                                         "directory, '" +
                                         (directory.empty() ? "." : directory) + "')"));
  }
  return resolved;
}

using C = CampaignConfig;

// A campaign file's key naming a file beside it.
ConfigSchema<C>::Field file_key(const std::string& key, std::string C::*member,
                                Presence presence = Presence::kRequired) {
  return custom<C>(describe_field(key, "file", presence),
                   [key, member, presence](const ConfigMap& root, C& c) {
                     if (presence == Presence::kOptional && !root.has(key)) return;
                     c.*member = file_at(root, key, root.text(key));
                   });
}

PlantFactory plant_of(const ConfigMap& root, const C& c) {
  try {
    return PlantFactory(c.plant, c.plant_config);
  } catch (const std::invalid_argument& e) {
    throw root.error("plant", e.what());
  }
}

void read_parameters(const ConfigMap& root, C& c) {
  if (!root.has("parameters")) return;
  const PlantFactory plant = plant_of(root, c);
  const ConfigMap parameters = root.map("parameters");
  for (const std::string& name : parameters.keys()) {
    if (const auto o = plant_override(name, 1.0)) {
      // plant.<field> sets a number of the plant's config, plant_scale.<field> scales it.
      Distribution distribution =
          Distribution::read(parameters, name, o->scale ? std::optional(1.0) : std::nullopt,
                             o->scale ? kNonNegative : Range{});
      check_plant_parameter(plant, parameters, name, distribution);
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

void read_campaign_requirements(const ConfigMap& root, C& c) {
  // Property names are checked against what the suites and the task report when the
  // campaign is built (handover_campaign.cpp), with the file's line.
  if (root.has("requirements")) c.requirements = read_requirements(root, kProbability);
}

const ConfigSchema<SequentialCampaignOptions>& sequential_schema() {
  using T = SequentialTestOptions;
  static const ConfigSchema<T> test{
      field("threshold", &T::threshold, {0.0, 1.0}),
      field("indifference", &T::indifference, Presence::kOptional, {1e-6, 0.5}),
      field("alpha", &T::alpha, Presence::kOptional, {1e-9, 0.5}),
      field("beta", &T::beta, Presence::kOptional, {1e-9, 0.5}),
  };
  using S = SequentialCampaignOptions;
  static const ConfigSchema<S> schema{
      field("property", &S::property),
      flattened(&S::test, test),
      field("max_trials", &S::max_trials, Presence::kOptional, {1, 1e9}),
      field("batch_size", &S::batch_size, Presence::kOptional, {1, 1e6}),
  };
  return schema;
}

const ConfigSchema<KeptFailureCounts>& failure_traces_schema() {
  using K = KeptFailureCounts;
  static const ConfigSchema<K> schema{
      field("worst_per_property", &K::worst_per_property, Presence::kOptional, {0, 1e6}),
      custom<K>(describe_field("first", "whole number or all", Presence::kOptional, "[0, 1e9]"),
                [](const ConfigMap& map, K& kept) {
                  if (!map.has("first")) return;
                  if (map.text("first") == "all")
                    kept.first_failures = std::nullopt;
                  else
                    kept.first_failures = static_cast<size_t>(map.whole_number("first", {0, 1e9}));
                }),
  };
  return schema;
}

}  // namespace

const ConfigSchema<CampaignConfig>& campaign_config_schema() {
  static const ConfigSchema<C> estimator{
      field("name", &C::estimator, Presence::kOptional),
      field("k", &C::k, Presence::kOptional, {1, 100000}),
  };
  static const ConfigSchema<C> schema{
      {
          field("name", &C::name),
          field("seed", &C::seed, Presence::kOptional, {0, 9.007e15}),
          field("plant", &C::plant, Presence::kOptional),
          file_key("plant_config", &C::plant_config, Presence::kOptional),
          file_key("task", &C::task),
          file_key("model", &C::model),
          group("estimator", estimator, Presence::kOptional),
          field("policy", &C::policy, Presence::kOptional),
          field("scenarios", &C::scenarios),
          custom<C>(describe_field("parameters", "{name: distribution}", Presence::kOptional),
                    read_parameters),
          custom<C>(describe_field("suites", "list of files", Presence::kRequired),
                    [](const ConfigMap& root, C& c) {
                      for (const std::string& suite : root.text_list("suites"))
                        c.suites.push_back(file_at(root, "suites", suite));
                    }),
          field("confidence", &C::confidence, Presence::kOptional, {0.5, 0.999999}),
          field("trials", &C::trials, Presence::kOptional, {0, 1e9}),
          field("target_half_width", &C::target_half_width, Presence::kOptional, {0.0, 0.5}),
          section("sequential", &C::sequential, sequential_schema()),
          custom<C>(describe_field("requirements", "{property: {at_least or at_most}}",
                                   Presence::kOptional),
                    read_campaign_requirements),
          field("shrink", &C::shrink, Presence::kOptional),
          section("failure_traces", &C::failure_traces, failure_traces_schema(),
                  Presence::kOptional),
          section("rare_event", &C::rare_event, rare_event_options_schema(), Presence::kOptional),
      },
      [](const ConfigMap& root, const C& c) {
        plant_of(root, c);
        if (!c.policy.empty() && !parse_policy(c.policy))
          throw root.error(
              "policy", "unknown policy '" + c.policy + "'; expected scripted or estimate-driven");
        if (c.scenarios.empty()) throw root.error("scenarios", "expected at least one scenario");
        const int modes = (c.trials > 0) + (c.target_half_width > 0) + c.sequential.has_value();
        if (modes != 1)
          throw root.error("trials", "give exactly one of trials, target_half_width or sequential");
      }};
  return schema;
}

CampaignConfig CampaignConfig::parse(const std::string& text, const std::string& path) {
  CampaignConfig c;
  c.file = path;
  c.text = text;
  campaign_config_schema().read_into(ConfigMap::load_text(c.text, path), c);
  c.rare_event.seed = c.seed;
  return c;
}

}  // namespace handover
