// handover compare: a second recording of a task (hardware) against a first (simulation):
// lag, per-signal and per-mode-segment differences, and the PHA model's one-step prediction
// consistency (NIS) on the second.
#include <stdlib.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/shipped_config.hpp"
#include "core/trace_alignment.hpp"
#include "core/trace_comparison.hpp"
#include "pha/innovation_consistency.hpp"
#include "tools/commands.hpp"
#include "tools/plot_script.hpp"

namespace handover::cli {
namespace {

struct CompareOptions {
  std::string first;
  std::string second;
  std::string output;
  std::string plot;
  std::string model = shipped_config("pha_model.yaml");
  std::optional<double> mass_kg;
  ComparisonOptions comparison;
  ConsistencyOptions consistency;
};

nlohmann::json to_json(const std::array<SignalDifference, kComparedSignalCount>& signals) {
  nlohmann::json out;
  for (int i = 0; i < kComparedSignalCount; ++i) {
    const SignalDifference& d = signals[i];
    out[compared_signals()[i]] = {
        {"rms", d.rms},
        {"max_abs", d.max_abs},
        {"samples", d.samples},
        {"steady_samples", d.steady_samples},
        {"steady_offset", d.steady_offset ? nlohmann::json(*d.steady_offset) : nlohmann::json()}};
  }
  return out;
}

nlohmann::json to_json(const TraceComparison& c, const InnovationConsistency& nis,
                       const std::string& modes) {
  nlohmann::json segments = nlohmann::json::array();
  for (const SegmentComparison& s : c.segments)
    segments.push_back({{"mode", s.mode ? std::string(to_string(*s.mode)) : "unknown"},
                        {"start_s", s.start_s},
                        {"end_s", s.end_s},
                        {"signals", to_json(s.signals)}});
  return {{"lag_s", c.lag_s},
          {"lag_signal", c.lag_signal},
          {"lag_correlation", c.lag_correlation},
          {"compared_samples", c.compared_samples},
          {"overall", to_json(c.overall)},
          {"segments", segments},
          {"consistency",
           {{"modes", modes},
            {"steps", nis.steps},
            {"observation_size", nis.observation_size},
            {"mean_nis", nis.mean_nis},
            {"lower_bound", nis.lower_bound},
            {"upper_bound", nis.upper_bound},
            {"confidence", nis.confidence},
            {"consistent", nis.consistent}}}};
}

// A fresh directory under $TMPDIR for the plot's inputs, removed with everything in it.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "handover-compare-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a directory in " + pattern);
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string number_text(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

// The first trace's rows inside the overlap and the second aligned onto them, as two traces
// on the same times, drawn by plot_compare.py.
void plot_comparison(const Trace& first, const Trace& second, const TraceComparison& comparison,
                     const CompareOptions& options) {
  const AlignedTraces aligned = align(first, second, comparison.lag_s);
  Trace overlap;
  for (size_t row : aligned.first_rows) overlap.samples.push_back(first.samples[row]);
  const ScratchDirectory scratch;
  write_trace(overlap, scratch.file("first.csv"));
  write_trace(aligned.second, scratch.file("second.csv"));
  run_plot_script({"plot_compare.py",
                   {scratch.file("first.csv"), scratch.file("second.csv")},
                   {"--first-name", options.first, "--second-name", options.second, "--lag",
                    number_text(comparison.lag_s), "--lag-signal", comparison.lag_signal,
                    "--correlation", number_text(comparison.lag_correlation)},
                   options.plot,
                   "",
                   false});
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "Compare a second trace (hardware) with a first (simulation) and check the model on it");
  command->add_option("first", options->first, "Reference trace CSV (simulation)")->required();
  command->add_option("second", options->second, "Trace CSV to compare (hardware, imported)")
      ->required();
  command->add_option("-o,--output", options->output, "Report JSON to write");
  command->add_option(
      "--plot", options->plot,
      "PNG to draw: both traces per axis, their difference, mode segments, the lag");
  command->add_option("--model", options->model, "PHA model YAML for the consistency check")
      ->capture_default_str();
  command->add_option("--mass", options->mass_kg, "Object mass in kg (overrides the model's)")
      ->check(number_in(0.0, 100.0));
  command
      ->add_option("--lag-signal", options->comparison.lag_signal,
                   "Signal cross-correlated for the lag: pos_x ... xd2_z or speed")
      ->capture_default_str();
  command->add_option("--max-lag", options->comparison.max_lag_s, "Largest lag tried, s")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  command
      ->add_option("--settle", options->comparison.settle_time_s,
                   "Set points still this long (s) make a sample steady")
      ->capture_default_str();
  command
      ->add_option("--confidence", options->consistency.confidence,
                   "Two-sided NIS interval probability")
      ->check(CLI::Range(0.5, 0.9999))
      ->capture_default_str();
  command->callback([options] {
    if (!options->output.empty()) check_writable(options->output);
    if (!options->plot.empty()) check_plot_output(options->plot);
    const Trace first = read_trace(options->first);
    const Trace second = read_trace(options->second);
    const TraceComparison comparison = compare_traces(first, second, options->comparison);
    std::cout << comparison.BriefReport();

    const PhaModel model = PhaModel::load(options->model, options->mass_kg);
    const DiscreteModel discrete = discretise(model);
    const EstimatorInputs inputs = bind_trace(model, second, options->second);
    std::vector<int> modes = inputs.true_modes;
    std::string mode_source = "true mode";
    if (!second.has_true_mode()) {  // no truth on hardware: the estimator's MAP mode stands in
      auto estimator = make_estimator("kbest", discrete, EstimatorOptions{});
      modes.clear();
      for (const EstimateRow& row : estimate_trace(*estimator, inputs))
        modes.push_back(row.map_mode);
      mode_source = "k-best MAP mode";
    }
    const InnovationConsistency nis =
        innovation_consistency(discrete, inputs, modes, options->consistency);
    std::cout << "One-step predictions on " << options->second << " in the " << mode_source << ": "
              << nis.BriefReport() << '\n';
    if (!options->output.empty()) {
      AtomicFile file(options->output);
      file.stream() << to_json(comparison, nis, mode_source).dump(2) << '\n';
      file.commit();
      std::cout << "Report written to " << options->output << ".\n";
    }
    if (!options->plot.empty()) plot_comparison(first, second, comparison, *options);
  });
}

}  // namespace handover::cli
