// handover calibrate: WAM2's impedance parameters (m2, K_P2, K_D2) and a constant bias force
// fitted to a recording, written as a model file the estimator loads.
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/shipped_config.hpp"
#include "pha/impedance_calibration.hpp"
#include "pha/trace_estimation.hpp"
#include "tools/commands.hpp"

namespace handover::cli {
namespace {

struct CalibrateOptions {
  std::string trace;
  std::string output;
  std::string model = shipped_config("pha_model.yaml");
  std::optional<double> mass_kg;
  CalibrationOptions calibration;
};

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* command = app.add_subcommand(
      "calibrate",
      "Fit WAM2's mass, stiffness, damping and bias force to a trace; write a model YAML");
  command
      ->add_option("trace", options->trace,
                   "Trace CSV (evenly spaced; imported hardware or simulated)")
      ->required();
  command->add_option("-o,--output", options->output, "Calibrated model YAML to write")->required();
  command->add_option("--model", options->model, "Impedance PHA model to start from and to rewrite")
      ->capture_default_str();
  command
      ->add_option("--mass", options->mass_kg,
                   "Object mass in kg held in the WAM2 segments (default: the model's)")
      ->check(number_in(0.0, 100.0));
  command
      ->add_option("--min-segment", options->calibration.minimum_segment_s,
                   "Shortest mode segment used, s")
      ->capture_default_str();
  command->callback([options] {
    check_writable(options->output);  // before the fit, not after it
    const ConfigMap root = ConfigMap::load_file(options->model);
    const ConfigMap dynamics = root.map("dynamics");
    if (dynamics.text("type") != "impedance")
      throw dynamics.error("type", "calibration starts from an impedance model");
    const ImpedanceParameters initial =
        impedance_parameters_schema().read(dynamics.map("impedance"));
    options->calibration.object_mass_kg =
        options->mass_kg ? *options->mass_kg : dynamics.number("object_mass_kg", kNonNegative);
    const Trace trace = read_trace(options->trace);
    std::vector<std::optional<GraspMode>> modes;
    std::string mode_source = "the trace's true mode";
    if (trace.has_true_mode()) {
      for (const TraceSample& s : trace.samples) modes.push_back(s.mode);
    } else {  // hardware: the estimator's MAP mode stands in for the truth
      const PhaModel model = PhaModel::load(options->model, options->mass_kg);
      const DiscreteModel discrete = discretise(model);
      auto estimator = make_estimator("kbest", discrete, EstimatorOptions{});
      for (const EstimateRow& row :
           estimate_trace(*estimator, bind_trace(model, trace, options->trace)))
        modes.push_back(parse_grasp_mode(model.modes[row.map_mode]));
      mode_source = "the k-best MAP mode";
    }
    const CalibrationSummary summary =
        calibrate_impedance(trace, modes, initial, options->calibration);
    write_calibrated_model(options->model, summary.estimate, options->output);
    std::cout << "Segments from " << mode_source << ", object mass "
              << options->calibration.object_mass_kg << " kg. " << summary.BriefReport()
              << "\nModel written to " << options->output << ".\n";
  });
}

}  // namespace handover::cli
