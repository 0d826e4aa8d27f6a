// handover-wam: the hand-over task on WAM2 with the estimator in the loop, recorded as a trace
// (the schema `handover simulate` writes; no true mode). Built with HANDOVER_WITH_LIBBARRETT it
// links Barrett's libbarrett (GPL-3.0) and drives the real arm; otherwise the simulated WAM
// (plants/wam_driver/simulated_wam; --config configs/wam_driver_simulated.yaml).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/shipped_config.hpp"
#include "core/task.hpp"
#include "plants/wam_driver/wam_driver_plant.hpp"
#include "simulation/online_trial.hpp"

int main(int argc, char** argv) {
  using namespace handover;
  CLI::App app("Run the hand-over task on the real WAM2 (libbarrett) and record its trace");
  std::string driver = shipped_config("wam_driver.yaml"), task_file = shipped_config("task.yaml");
  std::string model_file = shipped_config("pha_model.yaml"), scenario = "transfer", output, policy;
  double mass_kg = 2.05;
  app.add_option("--config", driver, "WAM driver YAML")->capture_default_str();
  app.add_option("--task", task_file, "Task and scenarios YAML")->capture_default_str();
  app.add_option("--scenario", scenario, "Scenario of the task file")->capture_default_str();
  app.add_option("--model", model_file, "PHA model YAML")->capture_default_str();
  app.add_option("--mass", mass_kg, "Object mass in kg, known to the estimator")
      ->capture_default_str();
  app.add_option("--policy", policy, "Task executive: scripted or estimate-driven")
      ->check(CLI::IsMember({"scripted", "estimate-driven"}));
  app.add_option("-o,--output", output, "Trace CSV to write")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    check_writable(output);
    Task task = TaskConfig::load(task_file).task(scenario);
    if (!policy.empty()) task.plan.executive.policy = *parse_policy(policy);
    const DiscreteModel model = discretise(PhaModel::load(model_file, mass_kg));
    const WamDriverPlant plant(WamDriverConfig::load(driver));
    const OnlineTrial trial =
        run_online_trial(plant, plant.sample_period_s(), task, model, {mass_kg, 0, 0}, {});
    write_trace(trial.trace, output);
    // The last row's count: every period missed in the trial.
    const std::vector<std::string>& columns = trial.trace.extra_columns;
    const auto missed = std::find(columns.begin(), columns.end(), kMissedTicksColumn);
    const double missed_ticks =
        trial.trace.extra_values[trial.trace.extra_values.size() - columns.size() +
                                 static_cast<size_t>(missed - columns.begin())];
    std::cout << "Ran scenario '" << scenario << "' on WAM2: " << trial.trace.samples.size()
              << " samples; libbarrett's loop missed " << missed_ticks
              << " control periods; trace written to " << output << ".\n";
  } catch (const std::exception& error) {
    std::cerr << "handover-wam: error: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
