#include "properties/fig14_config.hpp"

#include "campaign/campaign_fingerprint.hpp"
#include "core/text_file.hpp"

namespace handover {

bool is_fig14_config(const ConfigMap& root) {
  return root.has("kind") && root.text("kind") == "fig14";
}

Fig14Config Fig14Config::load(const std::string& path) {
  Fig14Config c;
  c.file = path;
  c.text = read_text_file(path);
  const ConfigMap root = ConfigMap::load_text(c.text, path);
  auto file_or = [&](const std::string& key, const std::string& fallback) {
    return root.has(key) ? path_beside(path, root.text(key)) : fallback;
  };
  c.plant = root.text_or("plant", c.plant);
  c.task = file_or("task", default_task_path(c.plant));
  c.model = file_or("model", default_model_path(c.plant));
  c.plant_config = file_or("plant_config", "");
  try {
    c.built_plant = make_plant(c.plant, c.plant_config);
  } catch (const std::invalid_argument& e) {
    throw root.error("plant", e.what());
  }
  Fig14Options& options = c.options;
  options.scenarios = root.text_list("scenarios");
  options.masses_kg = root.numbers("masses_kg", 0, {0.0, 100.0});
  options.trials = root.integer("trials", {2, 1e8});
  options.seed = static_cast<uint64_t>(root.number_or("seed", 1, {0, 9e15}));
  options.estimator = root.text_or("estimator", options.estimator);
  options.estimator_options.k = root.integer_or("k", options.estimator_options.k, {1, 100000});
  if (root.has("requirements")) c.requirements = read_fig14_requirements(root, options.scenarios);
  root.text("kind");
  c.name = root.text("name");
  root.reject_unknown_keys();
  return c;
}

std::string Fig14Config::fingerprint() const {
  std::map<std::string, std::vector<std::string>> files = {{"task", {task}}, {"model", {model}}};
  if (!plant_config.empty()) files["plant_config"] = {plant_config};
  return campaign_fingerprint({name, options.seed, text, files, {"requirements"}});
}

}  // namespace handover
