// handover campaign: a Monte-Carlo campaign of hand-over trials with faults, checked against
// property suites, with each property's success probability and its confidence interval; or one
// of its trials alone (--trial), as a counterexample's reproduce command runs it. Under mpirun or
// srun (built with MPI) the campaign's trials are spread over the processes; rank 0 reports.
#include <filesystem>
#include <iostream>

#include "core/atomic_file.hpp"
#include "properties/counterexample.hpp"
#include "properties/distributed_campaign.hpp"
#include "properties/fig14.hpp"
#include "tools/commands.hpp"
#include "tools/config_paths.hpp"

namespace handover::cli {
namespace {

struct CampaignCommandOptions {
  std::string file;
  std::string output = "out";
  int threads = 0;
  std::optional<uint64_t> trial;
  std::vector<std::string> overrides;
  std::string trace;
};

TrialParameters with_overrides(TrialParameters parameters, const std::vector<std::string>& overrides) {
  for (const std::string& item : overrides) {
    const size_t equals = item.find('=');
    if (equals == std::string::npos)
      throw std::invalid_argument("--set expects name=value, got '" + item + "'");
    const std::string name = item.substr(0, equals);
    if (!parameters.count(name))
      throw std::invalid_argument("--set: the campaign draws no parameter '" + name + "'");
    try {
      parameters[name] = std::stod(item.substr(equals + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--set: '" + item.substr(equals + 1) + "' is not a number");
    }
  }
  return parameters;
}

void run_one_trial(const HandoverCampaign& campaign, const CampaignCommandOptions& o) {
  const HandoverTrial trial =
      campaign.run(*o.trial, with_overrides(campaign.draw_parameters(*o.trial), o.overrides));
  std::cout << "Trial " << *o.trial << " (" << trial.scenario << "), task outcome "
            << (trial.run.outcome ? to_string(*trial.run.outcome) : "unknown") << ":\n";
  for (const auto& [name, holds] : trial.outcome.verdicts)
    std::cout << "  " << (holds ? "holds  " : "FAILS  ") << name << '\n';
  if (!o.trace.empty()) {
    write_trace(trial.run.trace, o.trace);
    std::cout << "Trace written to " << o.trace << ".\n";
  }
}

// kind: fig14: the paper's Fig. 14 as a campaign file.
void run_fig14_campaign(const ConfigMap& root, const CampaignCommandOptions& o) {
  Fig14Options options;
  options.scenarios = root.text_list("scenarios");
  options.masses_kg = root.numbers("masses_kg", 0, {0.0, 100.0});
  options.trials = root.integer("trials", {2, 1e8});
  options.seed = static_cast<uint64_t>(root.number_or("seed", 1, {0, 9e15}));
  options.estimator = root.text_or("estimator", options.estimator);
  options.estimator_options.k = root.integer_or("k", options.estimator_options.k, {1, 100000});
  options.threads = o.threads;
  root.text("kind");
  root.text("name");
  root.reject_unknown_keys();
  const PlantChoice plant = make_plant("endpoint", "");
  const Fig14Summary summary = run_fig14(*plant.plant, plant.sample_period_s,
                                         TaskConfig::load(shipped_config("task.yaml")),
                                         shipped_config("pha_model.yaml"), options);
  std::filesystem::create_directories(o.output);
  AtomicFile file(o.output + "/fig14.json");
  nlohmann::json json = summary.to_json(options);
  json["plant"] = "endpoint";
  file.stream() << json.dump(2) << '\n';
  file.commit();
  std::cout << summary.table() << "Wall time " << summary.wall_time_s << " s for "
            << summary.cells.size() * options.trials << " trials; written to " << o.output
            << "/fig14.json.\n";
}

void run_whole_campaign(const HandoverCampaign& campaign, const CampaignCommandOptions& o,
                        const CampaignProcesses& processes) {
  const CampaignOptions options = campaign.runner_options(o.output, o.threads);
  if (processes.rank() == 0) {
    std::cout << "Campaign '" << campaign.config().name
              << "': " << plan_campaign(options).description;
    if (processes.size() > 1) std::cout << ", over " << processes.size() << " MPI processes";
    std::cout << ".\n";
  }
  const std::string failures = o.output + "/failures";
  const std::optional<CampaignSummary> summary =
      processes.run(options, [&](uint64_t trial) { return campaign(trial, failures); });
  if (!summary) return;  // not rank 0, which reports
  std::cout << summary->BriefReport();
  const auto counterexample = worst_counterexample(
      campaign, recover_trial_log(o.output + "/trials.jsonl"), campaign.config().shrink);
  if (!counterexample) {
    std::cout << "No trial failed.\n";
    return;
  }
  AtomicFile file(o.output + "/counterexample.json");
  file.stream() << counterexample->to_json().dump(2) << '\n';
  file.commit();
  std::cout << "Worst counterexample: trial " << counterexample->trial << " ("
            << counterexample->scenario << ") fails " << counterexample->property;
  if (counterexample->robustness) std::cout << " with robustness " << *counterexample->robustness;
  std::cout << "; shrunk in " << counterexample->evaluations << " runs to:";
  for (const auto& [name, value] : counterexample->minimal) std::cout << ' ' << name << '=' << value;
  std::cout << "\nReproduce: " << counterexample->reproduce << "\nFailing traces in " << failures
            << "/, details in " << o.output << "/counterexample.json.\n";
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  auto options = std::make_shared<CampaignCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "campaign", "Run a Monte-Carlo campaign of hand-over trials with faults against property suites");
  command->add_option("campaign", options->file, "Campaign YAML (see configs/campaigns/)")->required();
  command->add_option("-o,--output", options->output,
                      "Output directory: trials.jsonl, summary.json, failures/ (rerun to resume)")
      ->capture_default_str();
  command->add_option("--threads", options->threads, "Worker threads (0: all cores), per process under MPI")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  command->add_option("--trial", options->trial, "Run only this trial and print its verdicts");
  command->add_option("--set", options->overrides, "With --trial: change a drawn parameter (name=value)");
  command->add_option("--trace", options->trace, "With --trial: write the trial's trace here");
  command->callback([options] {
    const CampaignProcesses processes;  // MPI ranks under mpirun or srun, else this process
    const ConfigMap root = ConfigMap::load_file(options->file);
    const bool fig14 = root.has("kind") && root.text("kind") == "fig14";
    if (processes.size() > 1 && (fig14 || options->trial))
      throw std::invalid_argument("a Fig. 14 campaign or a single --trial runs in one process; "
                                  "start it without mpirun or srun");
    if (fig14) return run_fig14_campaign(root, *options);
    const HandoverCampaign campaign(CampaignConfig::load(options->file));
    if (options->trial) return run_one_trial(campaign, *options);
    if (!options->overrides.empty() || !options->trace.empty())
      throw std::invalid_argument("--set and --trace go with --trial");
    run_whole_campaign(campaign, *options, processes);
  });
}

}  // namespace handover::cli
