#include "properties/fig14_config.hpp"

#include "campaign/campaign_fingerprint.hpp"
#include "core/text_file.hpp"

namespace handover {

bool is_fig14_config(const ConfigMap& root) {
  return root.has("kind") && root.text("kind") == "fig14";
}

const ConfigSchema<Fig14Config>& fig14_config_schema() {
  using O = Fig14Options;
  static const ConfigSchema<O> options{
      field("scenarios", &O::scenarios),
      field("masses_kg", &O::masses_kg, {0.0, 100.0}),
      field("trials", &O::trials, {2, 1e8}),
      field("seed", &O::seed, Presence::kOptional, {0, 9e15}),
      field("estimator", &O::estimator, Presence::kOptional),
      field("k", &O::estimator_options, &EstimatorOptions::k, Presence::kOptional, {1, 100000}),
  };
  using C = Fig14Config;
  // The task and model a plant runs by default when the file names none.
  auto file_or_default = [](const std::string& key, std::string C::*member,
                            std::string (*fallback)(const std::string&)) {
    return custom<C>(describe_field(key, "file", Presence::kOptional, "the plant's default"),
                     [key, member, fallback](const ConfigMap& root, C& c) {
                       c.*member = root.has(key) ? path_beside(root.file(), root.text(key))
                                                 : fallback(c.plant);
                     });
  };
  static const ConfigSchema<C> schema{
      custom<C>(describe_field("kind", "name", Presence::kRequired, "fig14"),
                [](const ConfigMap& root, C&) { root.text("kind"); }),
      field("name", &C::name),
      field("plant", &C::plant, Presence::kOptional),
      file_or_default("task", &C::task, default_task_path),
      file_or_default("model", &C::model, default_model_path),
      custom<C>(describe_field("plant_config", "file", Presence::kOptional),
                [](const ConfigMap& root, C& c) {
                  if (root.has("plant_config"))
                    c.plant_config = path_beside(root.file(), root.text("plant_config"));
                }),
      flattened(&C::options, options),
      custom<C>(describe_field("requirements", "{[scenario.]map_error_percent: {at_most}}",
                               Presence::kOptional),
                [](const ConfigMap& root, C& c) {
                  if (root.has("requirements"))
                    c.requirements = read_fig14_requirements(root, c.options.scenarios);
                }),
  };
  return schema;
}

Fig14Config Fig14Config::load(const std::string& path) {
  Fig14Config c;
  c.file = path;
  c.text = read_text_file(path);
  const ConfigMap root = ConfigMap::load_text(c.text, path);
  fig14_config_schema().read_into(root, c);
  try {
    c.built_plant = make_plant(c.plant, c.plant_config);
  } catch (const std::invalid_argument& e) {
    throw root.error("plant", e.what());
  }
  return c;
}

std::string Fig14Config::fingerprint() const {
  std::map<std::string, std::vector<std::string>> files = {{"task", {task}}, {"model", {model}}};
  if (!plant_config.empty()) files["plant_config"] = {plant_config};
  return campaign_fingerprint({name, options.seed, text, files, {"requirements"}});
}

}  // namespace handover
