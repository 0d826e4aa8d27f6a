// handover fig14: the paper's Fig. 14 (MAP error percentage against object mass, per scenario)
// from seeded trials on a plant, with confidence intervals: a Fig. 14 campaign
// (properties/fig14_campaign.hpp) run by the campaign engine and reported from its trial log,
// the same numbers as `handover campaign` on a kind: fig14 file with the same cells and seed.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "core/atomic_file.hpp"
#include "plants/plant_factory.hpp"
#include "properties/fig14.hpp"
#include "properties/fig14_campaign.hpp"
#include "tools/commands.hpp"

namespace handover::cli {
namespace {

// Where the campaign keeps its trial log: --log-dir, or a temporary directory removed
// afterwards (whether the run succeeds or not).
class LogDirectory {
 public:
  explicit LogDirectory(const std::string& requested) : path_(requested) {
    if (!path_.empty()) return;
    path_ =
        (std::filesystem::temp_directory_path() / ("handover-fig14-" + std::to_string(::getpid())))
            .string();
    std::filesystem::remove_all(path_);
    temporary_ = true;
  }
  ~LogDirectory() {
    std::error_code ignored;
    if (temporary_) std::filesystem::remove_all(path_, ignored);
  }
  LogDirectory(const LogDirectory&) = delete;
  LogDirectory& operator=(const LogDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool temporary_ = false;
};

void write_json(const std::string& path, const nlohmann::json& json) {
  AtomicFile file(path);
  file.stream() << json.dump(2) << '\n';
  file.commit();
}

// --estimator all: every comparison variant on the same seeded trials, with step times.
void report_comparison(const Fig14Campaign& campaign, const std::vector<Fig14Summary>& summaries,
                       const std::string& output, const std::string& plant_name) {
  const Fig14Options& options = campaign.options();
  const std::vector<EstimatorVariant>& variants = campaign.variants();
  nlohmann::json json;
  json["plant"] = plant_name;
  json["threads"] = options.threads;
  json["variants"] = nlohmann::json::array();
  for (size_t v = 0; v < variants.size(); ++v) {
    Fig14Options variant_options = options;
    variant_options.estimator = variants[v].estimator;
    variant_options.estimator_options = variants[v].options;
    nlohmann::json entry = summaries[v].to_json(variant_options);
    entry["label"] = variants[v].label;
    entry["microseconds_per_step"] = summaries[v].microseconds_per_step();
    json["variants"].push_back(entry);
  }
  write_json(output, json);
  std::cout << "Estimators on the " << plant_name << " plant, " << options.trials
            << " trials per cell (the same trials for each), "
            << (options.threads == 1 ? "one thread" : "threads: " + std::to_string(options.threads))
            << ":\n"
            << comparison_table(variants, summaries) << "\nWall time "
            << summaries.front().wall_time_s << " s; written to " << output << ".\n";
}

}  // namespace

void add_fig14_command(CLI::App& app) {
  auto options = std::make_shared<Fig14Options>();
  auto output = std::make_shared<std::string>();
  auto log_dir = std::make_shared<std::string>();
  auto plant_name = std::make_shared<std::string>("endpoint");
  auto plant_config = std::make_shared<std::string>();
  auto task_path = std::make_shared<std::string>();   // the plant's own when empty
  auto model_path = std::make_shared<std::string>();  // the plant's own when empty
  CLI::App* command = app.add_subcommand(
      "fig14", "Reproduce Fig. 14: MAP error percentage per scenario and object mass");
  command->add_option("--trials", options->trials, "Trials per scenario and mass")
      ->check(CLI::Range(2, 10000000))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Campaign seed")->capture_default_str();
  command->add_option("--scenarios", options->scenarios, "Scenarios")->capture_default_str();
  command->add_option("--masses", options->masses_kg, "Object masses in kg")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  command
      ->add_option(
          "--estimator", options->estimator,
          "Estimator: kbest, kbest-merge, imm, gpb2, exact; all: an accuracy-versus-cost table "
          "of kbest (k = 1, 5, 20, 100), kbest-merge, imm and gpb2 on the same trials")
      ->capture_default_str();
  command
      ->add_option("--merge-history", options->estimator_options.merge_history_steps,
                   "kbest-merge: earlier modes two trajectories must share to be merged")
      ->check(CLI::Range(0, 39))
      ->capture_default_str();
  command->add_option("--k", options->estimator_options.k, "Mode trajectories kept by k-best")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command->add_option("--threads", options->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  command->add_option("--plant", *plant_name, "Plant: endpoint, arm or bullet")
      ->capture_default_str();
  command->add_option("--config", *plant_config, "Plant config YAML");
  command->add_option("--task", *task_path, "Task and scenarios YAML (default: the plant's own)");
  command->add_option("--model", *model_path,
                      "PHA model YAML (default: configs/pha_model_bullet.yaml on the bullet plant, "
                      "configs/pha_model.yaml on the others)");
  command->add_option("-o,--output", *output, "JSON file for the table and per-trial values")
      ->required();
  command->add_option("--log-dir", *log_dir,
                      "Keep the campaign's trial log in this directory (rerun to resume); "
                      "default: a temporary one, removed afterwards");
  command->callback([=] {
    check_writable(*output);
    if (model_path->empty()) *model_path = default_model_path(*plant_name);
    const std::string task = task_path->empty() ? default_task_path(*plant_name) : *task_path;
    const PlantChoice choice = make_plant(*plant_name, *plant_config);
    const bool comparison = options->estimator == "all";
    const Fig14Campaign campaign(*choice.plant, choice.sample_period_s, TaskConfig::load(task),
                                 *model_path, *options,
                                 comparison ? comparison_variants(options->estimator_options)
                                            : std::vector<EstimatorVariant>{});
    const LogDirectory directory(*log_dir);
    const std::string inputs = *plant_name + "|" + *plant_config + "|" + task + "|" + *model_path;
    const std::vector<Fig14Summary> summaries = campaign.run(campaign.runner_options(
        directory.path(), fig14_fingerprint(campaign, inputs), options->threads));
    if (comparison) return report_comparison(campaign, summaries, *output, *plant_name);
    const Fig14Summary& summary = summaries.front();
    nlohmann::json json = summary.to_json(*options);
    json["plant"] = *plant_name;
    write_json(*output, json);
    std::cout << "Fig. 14 on the " << *plant_name << " plant, " << options->trials
              << " trials per cell, " << options->estimator
              << " (k = " << options->estimator_options.k
              << "): mean % of steps with MAP mode != true mode ["
              << map_error_interval_wording(options->confidence, options->trials < 10) << "]\n"
              << summary.table() << "Wall time " << summary.wall_time_s << " s; written to "
              << *output << ".\n";
  });
}

}  // namespace handover::cli
