// handover estimate: WAM2's grasp mode estimated over a recorded trace, scored against the
// trace's true mode where it has one.
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/shipped_config.hpp"
#include "pha/scoring.hpp"
#include "tools/commands.hpp"
#include "tools/trace_metadata.hpp"

namespace handover::cli {
namespace {

struct EstimateOptions {
  std::string trace;
  std::string output;
  std::string model = shipped_config("pha_model.yaml");
  std::optional<double> mass_kg;
  EstimatorOptions estimator_options;
  std::string estimator = "kbest";
  std::string summary;
};

void print_score(const EstimateScore& score, const PhaModel& model) {
  std::cout << std::fixed << std::setprecision(2) << "MAP mode differs from the true mode at "
            << score.map_errors << " of " << score.scored_steps << " steps ("
            << score.map_error_percent << " %).\nConfusion (rows: true mode, columns: MAP mode):\n"
            << std::setw(8) << "";
  for (const std::string& m : model.modes) std::cout << std::setw(8) << m;
  std::cout << '\n';
  for (int t = 0; t < model.mode_count(); ++t) {
    std::cout << std::setw(8) << model.modes[t];
    for (int m = 0; m < model.mode_count(); ++m) std::cout << std::setw(8) << score.confusion(t, m);
    std::cout << '\n';
  }
  for (const TransitionDelay& d : score.delays) {
    std::cout << "True " << model.modes[d.from] << " → " << model.modes[d.to] << " at " << d.time_s
              << " s: ";
    if (d.delay_s)
      std::cout << "detected after " << *d.delay_s << " s\n";
    else
      std::cout << "not detected\n";
  }
}

// The numerical guards' work, if any: a user should know the estimate was restarted.
void print_recoveries(const std::vector<EstimateRow>& rows) {
  const auto recovered = [](const EstimateRow& row) { return row.recovered != Recovery::none; };
  const auto first = std::find_if(rows.begin(), rows.end(), recovered);
  if (first == rows.end()) return;
  std::cout << "Warning: the estimator re-initialised from the observation at "
            << std::count_if(rows.begin(), rows.end(), recovered)
            << " steps (column 'recovered'); the first at " << first->time_s
            << " s: " << to_string(first->recovered) << ".\n";
}

}  // namespace

void add_estimate_command(CLI::App& app) {
  auto options = std::make_shared<EstimateOptions>();
  CLI::App* command = app.add_subcommand(
      "estimate", "Estimate WAM2's grasp mode over a trace; score it against the true mode");
  command->add_option("trace", options->trace, "Trace CSV (the simulate output or a recording)")
      ->required();
  command->add_option("-o,--output", options->output, "Estimates CSV to write")->required();
  command->add_option("--model", options->model, "PHA model YAML")->capture_default_str();
  command
      ->add_option("--mass", options->mass_kg,
                   "Object mass in kg known to the estimator (overrides the model's)")
      ->check(number_in(0.0, 100.0));
  command->add_option("--k", options->estimator_options.k, "Mode trajectories kept by k-best")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command
      ->add_option("--estimator", options->estimator,
                   "Estimator: kbest, kbest-merge, imm, gpb2, exact")
      ->capture_default_str();
  command
      ->add_option("--merge-history", options->estimator_options.merge_history_steps,
                   "kbest-merge: earlier modes two trajectories must share to be merged")
      ->check(CLI::Range(0, 39))
      ->capture_default_str();
  command->add_option("--summary", options->summary, "Also write the score as JSON here");
  command->callback([options, command] {
    check_writable(options->output);
    if (!options->summary.empty()) check_writable(options->summary);
    const Trace trace = read_trace(options->trace);
    // What the trace was made with is the default: its object mass and its model file.
    if (const std::optional<double> mass = recorded_mass(trace, options->trace)) {
      if (!options->mass_kg) {
        options->mass_kg = *mass;
        std::cout << "Object mass " << format_number(*mass) << " kg from the trace ("
                  << options->trace << ", # object_mass_kg).\n";
      } else if (*options->mass_kg != *mass) {
        warn_conflict("--mass", format_number(*options->mass_kg), options->trace, "object_mass_kg",
                      format_number(*mass));
      }
    }
    if (const std::string* model = trace.metadata_value("model")) {
      const std::string* hash = trace.metadata_value("model_hash");
      const bool same = hash && file_content_hash(*model) == *hash;
      if (command->get_option("--model")->count() == 0) {
        if (same) {
          options->model = *model;
        } else {
          std::cerr << "Warning: the trace's model " << *model << " (" << options->trace
                    << ", # model) "
                    << (file_content_hash(*model).empty() ? "cannot be read"
                                                          : "has changed since the trace was made")
                    << "; using " << options->model << ".\n";
        }
      } else if (file_content_hash(options->model) != (hash ? *hash : "")) {
        warn_conflict("--model", options->model, options->trace, "model", *model);
      }
    }
    const PhaModel model = PhaModel::load(options->model, options->mass_kg);
    const DiscreteModel discrete = discretise(model);
    const EstimatorInputs inputs = bind_trace(model, trace, options->trace);
    auto estimator = make_estimator(options->estimator, discrete, options->estimator_options);
    const std::vector<EstimateRow> rows = estimate_trace(*estimator, inputs);
    write_estimates(model, rows, options->output);
    std::cout << "Estimated " << rows.size() << " steps with " << estimator->name()
              << (options->estimator.starts_with("kbest")
                      ? " (k = " + std::to_string(options->estimator_options.k) + ")"
                      : "")
              << "; estimates written to " << options->output << ".\n";
    print_recoveries(rows);
    if (!trace.has_true_mode()) {
      std::cout << "The trace has no true mode column; nothing to score.\n";
      return;
    }
    const EstimateScore score = score_estimates(rows, inputs.true_modes, model.mode_count());
    print_score(score, model);
    if (!options->summary.empty()) {
      AtomicFile file(options->summary);
      file.stream() << to_json(score, model.modes).dump(2) << '\n';
      file.commit();
    }
  });
}

}  // namespace handover::cli
