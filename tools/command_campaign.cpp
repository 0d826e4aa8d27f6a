// handover campaign: a Monte-Carlo campaign of hand-over trials with faults, checked against
// property suites, with each property's success probability and its confidence interval; or one
// of its trials alone (--trial), as a counterexample's reproduce command runs it. Under mpirun or
// srun (built with MPI) the campaign's trials are spread over the processes; rank 0 reports.
#include <filesystem>
#include <iostream>
#include <set>

#include "campaign/campaign_junit.hpp"
#include "campaign/distributed_campaign.hpp"
#include "campaign/statistics.hpp"
#include "campaign/trial_log.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/shipped_config.hpp"
#include "core/text_file.hpp"
#include "plants/plant_factory.hpp"
#include "properties/campaign_rare_event.hpp"
#include "properties/campaign_report_html.hpp"
#include "properties/counterexample.hpp"
#include "properties/coverage.hpp"
#include "properties/failure_traces.hpp"
#include "properties/fig14_campaign.hpp"
#include "properties/fig14_config.hpp"
#include "properties/kept_failures.hpp"
#include "tools/command_falsify.hpp"
#include "tools/commands.hpp"

namespace handover::cli {
namespace {

struct CampaignCommandOptions {
  std::string file;
  std::string output = "out";
  int threads = 0;
  std::optional<uint64_t> trial;
  std::vector<std::string> overrides;
  std::string trace;
  std::string junit;                       // a JUnit XML report to write
  std::string rare_event;                  // a property whose failure probability to estimate
  std::optional<std::string> keep_traces;  // "all" or a number: overrides failure_traces.first
  FalsifyCommandOptions falsification;
};

bool falsifies(const CampaignCommandOptions& o) {
  return !o.falsification.properties.empty() || !o.falsification.validate.empty();
}

// Checks, before any work, that `directory`/`name` can be written: the directory is made if
// missing (as the write would make it); an existing file there is replaced only when done.
void check_output_file(const std::string& directory, const std::string& name) {
  if (std::error_code ignored;
      std::filesystem::exists(directory, ignored) && !std::filesystem::is_directory(directory))
    throw InputError(directory, 0, "", "is not a directory; expected an output directory (-o)");
  std::filesystem::create_directories(directory);
  check_writable(directory + "/" + name);  // probes name.partial; an existing file is kept
}

TrialParameters with_overrides(TrialParameters parameters,
                               const std::vector<std::string>& overrides) {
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

// The HTML report beside summary.json, from the finished directory (as `handover report` writes
// it), after every other file; it only reads them.
void write_report(const std::string& directory) {
  const WrittenReport report = write_campaign_report(directory, directory + "/report.html");
  std::cout << "Report written to " << report.path << ".\n";
}

void write_junit(const std::string& path, const JUnitTestSuite& suite) {
  AtomicFile file(path);
  file.stream() << junit_xml(suite);
  file.commit();
}

// After the report: exit 2 when a requirement is violated, else 3 when one is undecided.
void exit_on_requirements(const std::vector<RequirementResult>& requirements) {
  switch (overall_verdict(requirements)) {
    case RequirementVerdict::met:
      return;
    case RequirementVerdict::violated:
      throw CLI::RuntimeError(2);
    case RequirementVerdict::undecided:
      throw CLI::RuntimeError(3);
  }
}

void run_one_trial(const HandoverCampaign& campaign, const CampaignCommandOptions& o) {
  if (!o.trace.empty()) check_writable(o.trace);  // before the trial, not after it
  const HandoverTrial trial =
      campaign.run(*o.trial, with_overrides(campaign.draw_parameters(*o.trial), o.overrides));
  std::cout << "Trial " << *o.trial << " (" << trial.scenario << "), task outcome "
            << (trial.run.outcome ? to_string(*trial.run.outcome) : "unknown") << ":\n";
  // Requirements hold or fail; outcome.* indicators only say what happened.
  for (const auto& [name, holds] : trial.outcome.verdicts)
    if (!is_indicator(name)) std::cout << "  " << (holds ? "holds  " : "FAILS  ") << name << '\n';
  for (const auto& [name, happened] : trial.outcome.verdicts)
    if (is_indicator(name) && happened)
      std::cout << "  outcome " << name << " (an indicator the campaign counts, not a "
                << "requirement)\n";
  if (!o.trace.empty()) {
    write_trace(trial.run.trace, o.trace);
    std::cout << "Trace written to " << o.trace << ".\n";
  }
  // As `handover check`: exit 2 when a requirement fails.
  if (any_requirement_failed(trial.outcome)) throw CLI::RuntimeError(2);
}

// kind: fig14: the paper's Fig. 14 as a campaign file (properties/fig14_config.hpp), on any
// plant, run like every campaign (resumed, spread over MPI ranks) and reported from its log.
void run_fig14_campaign(const CampaignCommandOptions& o, const CampaignProcesses& processes) {
  const Fig14Config config = Fig14Config::load(o.file);
  const Fig14Campaign campaign(*config.built_plant.plant, config.built_plant.sample_period_s,
                               TaskConfig::load(config.task), config.model, config.options);
  const CampaignOptions options =
      campaign.runner_options(o.output, config.fingerprint(), o.threads);
  if (processes.rank() == 0) {
    std::cout << "Fig. 14 campaign '" << config.name << "': " << config.options.scenarios.size()
              << " scenarios x " << config.options.masses_kg.size() << " masses x "
              << config.options.trials << " trials";
    if (processes.size() > 1) std::cout << ", over " << processes.size() << " MPI processes";
    std::cout << ".\n";
  }
  const std::optional<CampaignSummary> summary =
      processes.run(options, [&](uint64_t trial) { return campaign(trial); });
  if (!summary) return;  // not rank 0, which reports
  std::cout << summary->BriefReport();
  const Fig14Summary fig14 = campaign.report(o.output, *summary).front();
  const std::vector<RequirementResult> requirements =
      judge_fig14_requirements(config.requirements, fig14, config.options.confidence);
  AtomicFile file(o.output + "/fig14.json");
  nlohmann::json json = fig14.to_json(config.options);
  json["plant"] = config.plant;
  if (!requirements.empty()) {
    json["requirements"] = nlohmann::json::array();
    for (const RequirementResult& result : requirements)
      json["requirements"].push_back(result.to_json());
  }
  file.stream() << json.dump(2) << '\n';
  file.commit();
  std::cout << fig14.table() << "Wall time " << fig14.wall_time_s << " s for " << campaign.trials()
            << " trials; written to " << o.output << "/fig14.json.\n";
  if (!requirements.empty())
    std::cout << "MAP mode wrong (% of steps) per cell: "
              << map_error_interval_wording(config.options.confidence, config.options.trials < 10)
              << "\n"
              << requirements_table(requirements, config.options.confidence);
  if (!o.junit.empty()) {
    // The requirements on the cells are this campaign's (the runner judged none).
    CampaignSummary judged = *summary;
    judged.requirements = requirements;
    write_junit(o.junit, campaign_junit(config.name, judged,
                                        [](const std::string&) { return std::string(); }));
  }
  write_report(o.output);
  exit_on_requirements(requirements);
}

void run_falsification(const HandoverCampaign& campaign, const CampaignCommandOptions& o) {
  check_output_file(o.output, "falsification.json");
  check_output_file(o.output, "falsification.csv");
  run_falsification(campaign, o.falsification, o.trial.value_or(0), o.threads, o.output);
}

void run_rare_event(const HandoverCampaign& campaign, const CampaignCommandOptions& o) {
  campaign.check_property_name(o.rare_event);
  check_output_file(o.output, "rare_event.json");
  std::cerr << "Estimating P(" << o.rare_event << " fails) by cross-entropy importance sampling, "
            << campaign.config().rare_event.samples_per_stage << " runs a stage\n";
  const CampaignRareEvent found = estimate_failure_probability(
      campaign, o.rare_event, o.threads, [](const RareEventStage& stage, uint64_t simulations) {
        std::cerr << "  level " << stage.level << ", " << stage.failures << " of " << stage.samples
                  << " failing (" << simulations << " runs so far)\n";
      });
  AtomicFile file(o.output + "/rare_event.json");
  file.stream() << found.to_json().dump(2) << '\n';
  file.commit();
  std::cout << "Rare-event estimate over " << found.inputs.size()
            << " steered inputs (the scenario, each parameter's draw and gate):\n"
            << found.table() << "Details in " << o.output << "/rare_event.json.\n";
}

// The campaign's reports, reduced from the trials the estimates use as they come (in index
// order, resumed ones included), so they hold no trial records: the Fig. 14 error per scenario,
// the coverage of the automaton, the failures worth keeping and a list of every failing trial.
class CampaignReports {
 public:
  CampaignReports(const HandoverCampaign& campaign, KeptFailureCounts counts,
                  const std::string& failure_list)
      : model_(PhaModel::load(campaign.config().model)),
        coverage_(model_),
        kept_(campaign.config(), counts),
        failure_list_(failure_list) {
    failure_list_.stream() << "# The failing trials; rerun one with: handover campaign "
                           << campaign.config().file << " --trial <trial> --trace t.csv\n"
                           << "trial\tscenario\tfailed\n";
  }

  void add(const TrialRecord& record) {
    map_errors_.add(record);
    coverage_.add(record);
    kept_.add(record.index, record.outcome);
    if (!any_requirement_failed(record.outcome)) return;
    std::string failed;
    for (const auto& [name, holds] : record.outcome.verdicts)
      if (!holds && !is_indicator(name)) failed += (failed.empty() ? "" : ",") + name;
    failure_list_.stream() << record.index << '\t' << record.outcome.details.value("scenario", "")
                           << '\t' << failed << '\n';
  }

  const MapErrorByScenario& map_errors() const { return map_errors_; }
  const Coverage& coverage() const { return coverage_.coverage(); }
  const KeptFailures& kept() const { return kept_; }
  void commit_failure_list() { failure_list_.commit(); }

 private:
  PhaModel model_;
  MapErrorByScenario map_errors_;
  CoverageTally coverage_;
  KeptFailures kept_;
  AtomicFile failure_list_;
};

void run_whole_campaign(const HandoverCampaign& campaign, const CampaignCommandOptions& o,
                        const CampaignProcesses& processes) {
  const CampaignConfig& config = campaign.config();
  CampaignOptions options = campaign.runner_options(o.output, o.threads);
  KeptFailureCounts counts = config.failure_traces;
  if (o.keep_traces)
    counts.first_failures =
        *o.keep_traces == "all" ? std::nullopt : std::optional<size_t>(std::stoul(*o.keep_traces));
  if (processes.rank() == 0) {
    std::cout << "Campaign '" << config.name << "': " << plan_campaign(options).description;
    if (processes.size() > 1) std::cout << ", over " << processes.size() << " MPI processes";
    std::cout << ".\n";
  }
  std::optional<CampaignReports> reports;
  if (processes.rank() == 0) {
    check_output_file(o.output, "failures.tsv");
    reports.emplace(campaign, counts, o.output + "/failures.tsv");
    options.use_trial = [&](const TrialRecord& record) { reports->add(record); };
  }
  FailureTraces traces(o.output + "/failures", config, counts);
  const std::optional<CampaignSummary> summary =
      processes.run(options, [&](uint64_t trial) { return campaign(trial, &traces); });
  if (!summary) return;  // not rank 0, which reports
  std::cout << summary->BriefReport();
  // The Fig. 14 quantity over the trials the estimates use (a sequential test discards later
  // ones), per scenario.
  std::cout << reports->map_errors().report(config.confidence);
  const Coverage& coverage = reports->coverage();
  AtomicFile coverage_file(o.output + "/coverage.json");
  coverage_file.stream() << coverage.to_json().dump(2) << '\n';
  coverage_file.commit();
  std::cout << coverage.table() << "Coverage written to " << o.output << "/coverage.json.\n";
  reports->commit_failure_list();

  const KeptFailures& kept = reports->kept();
  const std::set<uint64_t> kept_trials = kept.trials();
  const std::vector<uint64_t> missing = traces.prune(kept_trials);
  const auto counterexample = worst_counterexample(campaign, kept, config.shrink);
  if (counterexample) {
    AtomicFile file(o.output + "/counterexample.json");
    file.stream() << counterexample->to_json().dump(2) << '\n';
    file.commit();
    const uint64_t with_trace = kept_trials.size() - missing.size();
    std::cout << describe(*counterexample) << "\n"
              << kept.failing_trials() << " failing trials, listed in " << o.output
              << "/failures.tsv; traces of " << with_trace << " in " << traces.directory()
              << "/ (the " << counts.worst_per_property << " worst per property and the "
              << (counts.first_failures ? "first " + std::to_string(*counts.first_failures)
                                        : std::string("others"))
              << "); details in " << o.output << "/counterexample.json.\n";
    if (!missing.empty())
      std::cout << missing.size() << " kept trials have no trace (run before traces were kept "
                << "this way); rerun one with --trial <trial> --trace t.csv.\n";
  } else {
    std::cout << (summary->errors.empty() ? "No trial failed.\n" : "No finished trial failed.\n");
  }
  if (!o.junit.empty()) {
    // Each failing case names its property's worst trial, as run (the shrunk one for the
    // property of the campaign's worst counterexample).
    write_junit(o.junit, campaign_junit(config.name, *summary, [&](const std::string& property) {
                  if (counterexample && counterexample->property == property)
                    return describe(*counterexample);
                  const auto worst = worst_counterexample(campaign, kept, false, property);
                  return worst ? describe(*worst) : std::string();
                }));
  }
  write_report(o.output);
  // Trials that threw were recorded and listed (BriefReport); the campaign fails with exit 1,
  // whatever the requirements' verdicts.
  if (!summary->errors.empty())
    throw std::runtime_error(std::to_string(summary->errors.size()) + " of " +
                             std::to_string(summary->trials) +
                             " trials threw (listed above and in " + o.output + "/summary.json)");
  exit_on_requirements(summary->requirements);
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  auto options = std::make_shared<CampaignCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "campaign",
      "Run a Monte-Carlo campaign of hand-over trials with faults against property suites");
  command->add_option("campaign", options->file, "Campaign YAML (see configs/campaigns/)")
      ->required();
  command
      ->add_option("-o,--output", options->output,
                   "Output directory: trials.jsonl, summary.json, failures/ (rerun to resume)")
      ->capture_default_str();
  command
      ->add_option("--threads", options->threads,
                   "Worker threads (0: all cores), per process under MPI")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  command->add_option("--trial", options->trial, "Run only this trial and print its verdicts");
  command->add_option("--set", options->overrides,
                      "With --trial: change a drawn parameter (name=value)");
  command->add_option("--trace", options->trace, "With --trial: write the trial's trace here");
  command->add_option("--junit", options->junit,
                      "Also write a JUnit XML report here: a test case per requirement (per "
                      "property when the campaign has none)");
  command
      ->add_option("--keep-traces", options->keep_traces,
                   "Keep the traces of the first N failing trials (or all) besides the worst per "
                   "property (default: the campaign's failure_traces, else 10)")
      ->check(CLI::IsMember({"all"}) | CLI::NonNegativeNumber);
  add_falsify_options(*command, options->falsification);
  command->add_option("--rare-event", options->rare_event,
                      "Estimate the probability that this property (suite.property) fails, by "
                      "cross-entropy importance sampling (the campaign's rare_event: options); "
                      "writes rare_event.json");
  command->callback([options] {
    const CampaignProcesses processes;  // MPI ranks under mpirun or srun, else this process
    check_falsify_options(options->falsification);
    if (!options->junit.empty()) {
      if (options->trial || falsifies(*options) || !options->rare_event.empty())
        throw std::invalid_argument(
            "--junit reports a whole campaign, not --trial, --falsify, --validate or "
            "--rare-event");
      check_writable(options->junit);  // before the campaign, not after it
    }
    const ConfigMap root = ConfigMap::load_file(options->file);
    if (is_fig14_config(root)) return run_fig14_campaign(*options, processes);
    const bool search = falsifies(*options) || !options->rare_event.empty();
    if (processes.size() > 1 && (options->trial || search))
      throw std::invalid_argument(
          "--trial, --falsify, --validate and --rare-event run in one process; start them "
          "without mpirun or srun");
    if (falsifies(*options) && !options->rare_event.empty())
      throw std::invalid_argument("give one of --falsify (or --validate) and --rare-event");
    const HandoverCampaign campaign(CampaignConfig::load(options->file));
    if (!options->falsification.validate.empty())
      return run_validation(campaign, options->falsification.validate, options->threads);
    if (!options->falsification.properties.empty()) return run_falsification(campaign, *options);
    if (!options->rare_event.empty()) {
      if (options->trial)
        throw std::invalid_argument("--rare-event runs its own trials, not --trial");
      return run_rare_event(campaign, *options);
    }
    if (options->trial) return run_one_trial(campaign, *options);
    if (!options->overrides.empty() || !options->trace.empty())
      throw std::invalid_argument("--set and --trace go with --trial");
    run_whole_campaign(campaign, *options, processes);
  });
}

}  // namespace handover::cli
