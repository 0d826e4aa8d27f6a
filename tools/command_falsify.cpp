#include "tools/command_falsify.hpp"

#include <iostream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "properties/falsification_report.hpp"
#include "properties/falsification_validation.hpp"

namespace handover::cli {
namespace {

void print_single_run(const CampaignFalsification& found) {
  std::cout << "Falsifying " << found.property << " on trial " << found.trial << " over";
  for (const std::string& name : found.varied) std::cout << ' ' << name;
  std::cout << ": lowest robustness " << found.robustness << " in " << found.evaluations
            << " runs (" << (found.robustness < 0.0 ? "falsified" : "not falsified") << ") at:";
  for (const auto& [name, value] : found.parameters) std::cout << ' ' << name << '=' << value;
  std::cout << "\nReproduce: " << found.reproduce << '\n';
}

}  // namespace

void add_falsify_options(CLI::App& command, FalsifyCommandOptions& options) {
  command
      .add_option("--falsify", options.properties,
                  "Search the parameters' ranges for the lowest robustness of these properties "
                  "(suite.property, repeatable or comma-separated) on trial --trial (default 0); "
                  "writes falsification.json and the validation CSV falsification.csv")
      ->delimiter(',')
      ->allow_extra_args(false);
  command
      .add_option("--optimiser", options.optimiser,
                  "With --falsify: uniform, compass (uniform samples, then a compass search), or "
                  "pagmo2's cmaes, xnes, simulated_annealing, de, sade, pso")
      ->check(CLI::IsMember([] {
        std::vector<std::string> names;
        for (Optimiser optimiser : all_optimisers()) names.push_back(to_string(optimiser));
        return names;
      }()))
      ->capture_default_str();
  command
      .add_option("--samples", options.search.samples,
                  "With --falsify --optimiser compass: uniform draws over the box before the "
                  "local search")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  command
      .add_option("--evaluations", options.search.max_evaluations,
                  "With --falsify: the simulation budget of each run")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  command
      .add_option("--population", options.search.population,
                  "With --falsify: the pagmo2 optimisers' population (at least 7), evaluated in "
                  "parallel; also the batch of uniform draws")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command
      .add_option("--repeat", options.repeat,
                  "With --falsify: an ARCH-COMP-style report of this many runs per property "
                  "(seeds seed, seed+1, ...), each stopping at its first falsification")
      ->check(CLI::Range(1, 100000));
  command.add_option("--validate", options.validate,
                     "Re-simulate every falsified row of this validation CSV (falsification.csv) "
                     "and confirm that it fails again; exit 2 when one does not");
}

void check_falsify_options(const FalsifyCommandOptions& options) {
  if (options.repeat && options.properties.empty())
    throw std::invalid_argument("--repeat goes with --falsify");
  if (!options.validate.empty() && !options.properties.empty())
    throw std::invalid_argument("--validate re-simulates a CSV; run it without --falsify");
}

void run_falsification(const HandoverCampaign& campaign, const FalsifyCommandOptions& options,
                       uint64_t trial, int threads, const std::string& output) {
  FalsificationReportOptions report_options;
  report_options.properties = options.properties;
  report_options.trial = trial;
  report_options.repetitions = options.repeat.value_or(1);
  report_options.search = options.search;
  report_options.search.optimiser = parse_optimiser(options.optimiser);
  report_options.search.seed = campaign.config().seed;
  report_options.search.stop_at_failure = options.repeat.has_value();
  report_options.threads = threads;
  const FalsificationReport report = run_falsification_report(campaign, report_options);

  AtomicFile json(output + "/falsification.json");
  json.stream() << report.to_json().dump(2) << '\n';
  AtomicFile csv(output + "/falsification.csv");
  write_validation_csv(report, csv.stream());
  json.commit();
  csv.commit();
  if (report.runs.size() == 1)
    print_single_run(report.runs.front().found);
  else
    std::cout << report.table() << "Wall time " << report.wall_time_s << " s.\n";
  std::cout << "Details in " << output << "/falsification.json; re-simulate the falsifying runs "
            << "with: handover campaign " << campaign.config().file << " --validate " << output
            << "/falsification.csv\n";
}

void run_validation(const HandoverCampaign& campaign, const std::string& csv, int threads) {
  const ValidationSummary summary = validate_falsifications(campaign, csv, threads);
  std::cout << summary.table();
  uint64_t again = 0;
  for (const ValidationResult& r : summary.results) again += r.fails_again();
  std::cout << again << " of " << summary.results.size()
            << " falsifying rows fail again when re-simulated (" << summary.not_falsified
            << " rows were not falsified).\n";
  if (!summary.all_fail_again()) throw CLI::RuntimeError(2);
}

}  // namespace handover::cli
