// handover simulate: one run of the hand-over task on a plant, written as a trace.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/task.hpp"
#ifdef HANDOVER_WITH_BULLET
#include "plants/bullet/bullet_frames.hpp"
#endif
#include "plants/plant_factory.hpp"
#include "simulation/online_trial.hpp"
#include "tools/commands.hpp"
#include "tools/trace_metadata.hpp"
#include "tools/version.hpp"

namespace handover::cli {
namespace {

struct SimulateOptions {
  std::string scenario = "transfer";
  double mass_kg = 2.05;
  uint64_t seed = 1;
  uint64_t trial = 0;
  std::string plant = "endpoint";
  std::string config;
  std::string task;   // the plant's own shipped task when empty
  std::string model;  // the plant's own shipped model when empty (default_model_path)
  std::string policy;
  int k = 20;
  std::string output;
  std::string frames;
};

std::string format_seconds(double seconds) {
  std::ostringstream text;
  text.precision(4);
  text << seconds << " s";
  return text.str();
}

std::string summary_of(const OnlineTrial& trial, const SimulateOptions& o, const std::string& plant,
                       const Task& task) {
  const Trace& trace = trial.trace;
  std::ostringstream text;
  text.precision(3);
  double worst_error = 0.0, worst_time = 0.0;
  std::string modes;
  for (size_t k = 0; k < trace.samples.size(); ++k) {
    const TraceSample& s = trace.samples[k];
    const double error = (s.position_m - s.setpoint2_m).norm();
    if (error > worst_error) worst_error = error, worst_time = s.time_s;
    if (s.mode && (k == 0 || trace.samples[k - 1].mode != s.mode)) {
      std::ostringstream change;
      change.precision(4);
      change << (k == 0 ? "" : " → ") << to_string(*s.mode) << (k == 0 ? "" : " at ");
      if (k > 0) change << s.time_s << " s";
      modes += change.str();
    }
  }
  if (modes.empty()) modes = "unknown (the plant records none)";
  text << "Simulated scenario '" << o.scenario << "' on the " << plant << " plant with a "
       << o.mass_kg << " kg object (seed " << o.seed << ", trial " << o.trial
       << "): " << trace.samples.size() << " samples over " << trace.samples.back().time_s
       << " s. True grasp mode: " << modes << ". WAM2's largest distance from its set point was "
       << worst_error * 100.0 << " cm (at " << worst_time << " s). The "
       << to_string(task.plan.executive.policy) << " task executive "
       << (trial.decided_at_s ? "decided at " + format_seconds(*trial.decided_at_s)
                              : std::string("never decided"))
       << (trial.decision_reason.empty() ? std::string() : " (" + trial.decision_reason + ")")
       << "; task outcome: "
       << (trial.outcome ? to_string(*trial.outcome) : "unknown (no true mode)") << ".";
  if (!trial.renamed_plant_columns.empty())
    text << " The replayed trace's own estimate (" << trial.renamed_plant_columns.size()
         << " columns) is kept as recorded_<name>"
         << (trial.dropped_plant_columns.empty()
                 ? std::string()
                 : "; its older recorded_* columns (" +
                       std::to_string(trial.dropped_plant_columns.size()) + ") are dropped")
         << ".";
  text << " Trace (with the online estimate) written to " << o.output << ".";
  if (!o.frames.empty()) text << " Frames written to " << o.frames << ".";
  return text.str();
}

// A file the trace names in its metadata, with its content hash beside it.
void record_file(Trace& trace, const std::string& key, const std::string& path) {
  if (path.empty()) return;
  trace.set_metadata(key, path);
  trace.set_metadata(key + "_hash", file_content_hash(path));
}

// What the run was made with, as the trace's metadata (docs/traces.md).
void record_metadata(Trace& trace, const SimulateOptions& o, const std::string& plant,
                     const Task& task) {
  std::vector<std::pair<std::string, std::string>> recorded = std::move(trace.metadata);
  trace.metadata.clear();
  trace.set_metadata("made_by", "handover simulate");
  trace.set_metadata("tool_version", tool_version());
  trace.set_metadata("plant", plant);
  record_file(trace, "plant_config", o.config);
  trace.set_metadata("scenario", o.scenario);
  trace.set_metadata("object_mass_kg", format_number(o.mass_kg));
  trace.set_metadata("seed", std::to_string(o.seed));
  trace.set_metadata("trial", std::to_string(o.trial));
  record_file(trace, "task", o.task);
  record_file(trace, "model", o.model);
  trace.set_metadata("estimator", "kbest k=" + std::to_string(o.k));
  trace.set_metadata("policy", std::string(to_string(task.plan.executive.policy)));
  // A replay keeps what its recording was made with, under recorded_<key>.
  for (const auto& [key, value] : recorded)
    if (!key.starts_with("recorded_")) trace.set_metadata("recorded_" + key, value);
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Run the hand-over task once on a plant and write its trace (CSV)");
  command
      ->add_option("--scenario", options->scenario,
                   "Scenario from the task file: transfer, missed, stuck, slipped")
      ->capture_default_str();
  command->add_option("--mass", options->mass_kg, "Object mass in kg")
      ->check(number_in(0.0, 100.0))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the run's random streams")
      ->capture_default_str();
  command
      ->add_option("--trial", options->trial, "Trial index: the streams derive from (seed, trial)")
      ->capture_default_str();
  command
      ->add_option("--plant", options->plant,
                   "Plant: endpoint; arm (two WAM4 arms); bullet (contact plant); "
                   "replay (--config: the trace to replay)")
      ->capture_default_str();
  command->add_option("--config", options->config,
                      "Plant config YAML (default: the shipped configs/plant_<plant>.yaml)");
  command->add_option("--task", options->task,
                      "Task and scenarios YAML (default: the plant's own, configs/task.yaml, "
                      "task_arm.yaml or task_bullet.yaml)");
  command->add_option("--model", options->model,
                      "PHA model YAML of the estimator in the loop (default: "
                      "configs/pha_model_bullet.yaml on the bullet plant, configs/pha_model.yaml "
                      "on the others)");
  command->add_option("--k", options->k, "Mode trajectories kept by the k-best estimator")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command
      ->add_option("--policy", options->policy,
                   "Task executive: scripted or estimate-driven (default: the task file's)")
      ->check(CLI::IsMember({"scripted", "estimate-driven"}));
  command->add_option("-o,--output", options->output, "Trace CSV to write")->required();
  command->add_option("--frames", options->frames,
                      "Also write the scene at every sample (boxes, arm chains, true mode) as "
                      "JSON, for handover plot-frames (bullet plant only)");
  command->callback([options, command] {
    check_writable(options->output);
    if (!options->frames.empty()) {
      if (options->plant != "bullet")
        throw std::runtime_error("--frames: only the bullet plant has a scene to draw, not the " +
                                 options->plant + " plant");
      check_writable(options->frames);
    }
    // A replay defaults its scenario and mass to what the recording was made with.
    std::optional<Trace> recording;
    if (options->plant == "replay" && !options->config.empty()) {
      recording = read_trace(options->config);
      const bool scenario_given = command->get_option("--scenario")->count() > 0;
      const bool mass_given = command->get_option("--mass")->count() > 0;
      if (const std::string* scenario = recording->metadata_value("scenario")) {
        if (!scenario_given)
          options->scenario = *scenario;
        else if (*scenario != options->scenario)
          warn_conflict("--scenario", options->scenario, options->config, "scenario", *scenario);
      }
      if (const std::optional<double> mass = recorded_mass(*recording, options->config)) {
        if (!mass_given)
          options->mass_kg = *mass;
        else if (*mass != options->mass_kg)
          warn_conflict("--mass", format_number(options->mass_kg), options->config,
                        "object_mass_kg", format_number(*mass));
      }
    }
    if (options->task.empty()) options->task = default_task_path(options->plant);
    Task task = TaskConfig::load(options->task).task(options->scenario);
    if (!options->policy.empty()) task.plan.executive.policy = *parse_policy(options->policy);
    const PlantChoice choice = make_plant(options->plant, options->config);
    // The estimator, like the paper's, knows the mass of the object it is handed.
    if (options->model.empty()) options->model = default_model_path(options->plant);
    const DiscreteModel model = discretise(PhaModel::load(options->model, options->mass_kg));
    OnlineTrialOptions trial_options;
    trial_options.estimator_options.k = options->k;
#ifdef HANDOVER_WITH_BULLET
    std::vector<BulletView> views;
    const auto* bullet = dynamic_cast<const BulletPlant*>(choice.plant.get());
    if (!options->frames.empty())
      trial_options.on_sample = [&](const PlantState& state) {
        views.push_back(bullet->view(state));
      };
#endif
    OnlineTrial trial =
        run_online_trial(*choice.plant, choice.sample_period_s, task, model,
                         {options->mass_kg, options->seed, options->trial}, trial_options);
    if (recording) trial.trace.metadata = recording->metadata;  // kept as recorded_<key>
    record_metadata(trial.trace, *options, choice.plant->name(), task);
    write_trace(trial.trace, options->output);
#ifdef HANDOVER_WITH_BULLET
    if (!options->frames.empty()) write_bullet_frames(views, trial.trace, options->frames);
#endif
    std::cout << summary_of(trial, *options, choice.plant->name(), task) << '\n';
    if (recording && task.plan.executive.policy == ExecutiveOptions::Policy::estimate_driven &&
        trial.decided_at_s)
      std::cout << "Note: a replay cannot follow a changed plan: its set points and hand "
                   "commands are the recording's, whatever the "
                << to_string(task.plan.executive.policy) << " executive decided at "
                << format_seconds(*trial.decided_at_s) << " (task outcome "
                << (trial.outcome ? to_string(*trial.outcome) : "unknown")
                << " is what the executive would have done, not what the replay shows).\n";
  });
}

}  // namespace handover::cli
