#include "properties/handover_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "campaign/campaign_fingerprint.hpp"
#include "core/config.hpp"
#include "core/edit_distance.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "pha/scoring.hpp"
#include "properties/counterexample.hpp"
#include "properties/coverage.hpp"
#include "properties/estimate_signals.hpp"

namespace handover {
namespace {

// Every way a task ends, one indicator each.
constexpr TaskOutcome kTaskOutcomes[] = {TaskOutcome::delivered, TaskOutcome::aborted_safely,
                                         TaskOutcome::dropped, TaskOutcome::unsafe};

double value_or(const TrialParameters& parameters, const std::string& name, double fallback) {
  auto found = parameters.find(name);
  return found == parameters.end() ? fallback : found->second;
}

std::vector<NumberOverride> plant_overrides(const TrialParameters& parameters) {
  std::vector<NumberOverride> overrides;
  for (const auto& [name, value] : parameters)
    if (auto o = plant_override(name, value)) overrides.push_back(*o);
  return overrides;
}

// The fault kinds a trial's parameters switch on, for the coverage table.
std::vector<std::string> active_faults(const TrialParameters& p) {
  std::vector<std::string> kinds;
  if (value_or(p, "fault.dropout_duration_s", 0.0) > 0.0) kinds.push_back("dropout");
  if (value_or(p, "fault.glitch_magnitude_m", 0.0) != 0.0) kinds.push_back("glitch");
  if (value_or(p, "fault.command_delay_s", 0.0) > 0.0) kinds.push_back("command delay");
  return kinds;
}

SensorFaults trial_faults(const TrialParameters& p) {
  return {value_or(p, "fault.dropout_start_s", 0.0), value_or(p, "fault.dropout_duration_s", 0.0),
          value_or(p, "fault.glitch_time_s", 0.0), value_or(p, "fault.glitch_magnitude_m", 0.0)};
}

}  // namespace

HandoverCampaign::HandoverCampaign(CampaignConfig config)
    : config_(std::move(config)),
      tasks_(TaskConfig::load(config_.task)),
      plant_(config_.plant, config_.plant_config),
      nominal_plant_(plant_.make()) {
  // Names the campaign file gives and another file resolves: an unknown one is blamed on the
  // campaign file's key, with what the other file said.
  auto blame_campaign = [&](const std::string& key, const std::exception& error) {
    return ConfigMap::load_text(config_.text, config_.file).error(key, error.what());
  };
  for (const std::string& scenario : config_.scenarios) {
    try {
      tasks_.task(scenario);  // known names
    } catch (const InputError& error) {
      throw blame_campaign("scenarios", error);
    }
  }
  for (const std::string& suite : config_.suites)
    suites_.push_back(PropertySuite::load_file(suite));
  const DiscreteModel model = discretise(PhaModel::load(config_.model));
  try {
    make_estimator(config_.estimator, model, {config_.k});
  } catch (const std::invalid_argument& error) {
    throw blame_campaign("estimator", error);
  }
  const std::vector<std::string> known = property_names();
  for (const Requirement& requirement : config_.requirements) {
    if (std::find(known.begin(), known.end(), requirement.property) != known.end()) continue;
    const std::string suggestion = nearest(requirement.property, known);
    std::string list;
    for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
    throw ConfigMap::load_text(config_.text, config_.file)
        .map("requirements")
        .error(requirement.property,
               "unknown property '" + requirement.property + "'; " +
                   (suggestion.empty() ? "the campaign reports " + list
                                       : "did you mean '" + suggestion + "'?"));
  }
}

void HandoverCampaign::check_property_name(const std::string& property) const {
  const std::vector<std::string> known = property_names();
  if (std::find(known.begin(), known.end(), property) != known.end()) return;
  const std::string suggestion = nearest(property, known);
  std::string list;
  for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument(
      "the campaign checks no property '" + property + "'; " +
      (suggestion.empty() ? "it checks " + list : "did you mean '" + suggestion + "'?"));
}

std::vector<std::string> HandoverCampaign::property_names() const {
  std::vector<std::string> names = {"task.safe"};
  for (TaskOutcome o : kTaskOutcomes) names.push_back("outcome." + std::string(to_string(o)));
  const auto runs = [&](const std::string& scenario) {
    return std::find(config_.scenarios.begin(), config_.scenarios.end(), scenario) !=
           config_.scenarios.end();
  };
  if (runs("transfer")) names.push_back("task.delivers_a_good_transfer");
  if (runs("stuck")) names.push_back("task.aborts_a_stuck_transfer");
  if (config_.plant == "bullet") names.push_back("physics.transferred");  // failures by physics
  for (const PropertySuite& suite : suites_)
    for (const Property& property : suite.properties)
      names.push_back(suite.name + "." + property.name);
  std::sort(names.begin(), names.end());
  return names;
}

TrialParameters HandoverCampaign::draw_parameters(uint64_t trial) const {
  RandomStream stream(config_.seed, trial, RandomPurpose::campaign_parameters);
  TrialParameters parameters;
  for (const auto& [name, distribution] : config_.parameters)
    parameters[name] = distribution.draw(stream);
  return parameters;
}

HandoverTrial HandoverCampaign::run(uint64_t trial, const TrialParameters& parameters) const {
  HandoverTrial result;
  result.scenario = config_.scenarios[trial % config_.scenarios.size()];
  result.parameters = parameters;
  Task task = tasks_.task(result.scenario);
  if (!config_.policy.empty()) task.plan.executive.policy = *parse_policy(config_.policy);
  const double mass = value_or(parameters, "object_mass_kg", 2.05);
  const std::vector<NumberOverride> overrides = plant_overrides(parameters);
  const PlantChoice trial_plant = overrides.empty() ? PlantChoice{} : plant_.make(overrides);
  const PlantChoice& plant = overrides.empty() ? nominal_plant_ : trial_plant;
  const DiscreteModel model = discretise(PhaModel::load(config_.model, mass));
  OnlineTrialOptions options;
  options.estimator = config_.estimator;
  options.estimator_options.k = config_.k;
  options.sensor_faults = trial_faults(parameters);
  options.command_delay_s = value_or(parameters, "fault.command_delay_s", 0.0);
  result.run = run_online_trial(*plant.plant, plant.sample_period_s, task, model,
                                {mass, config_.seed, trial}, options);

  TrialOutcome& outcome = result.outcome;
  nlohmann::json robustness = nlohmann::json::object();
  const SignalTable table = make_run_signal_table(result.run.trace);
  for (const PropertySuite& suite : suites_)
    for (const PropertyResult& r : check_suite(suite, table).results) {
      if (r.verdict == Verdict::not_applicable) continue;
      const std::string name = suite.name + "." + r.name;
      outcome.verdicts[name] = r.verdict == Verdict::holds;
      if (std::isfinite(*r.robustness_at_start)) robustness[name] = *r.robustness_at_start;
    }
  if (!result.run.outcome)
    throw std::invalid_argument("campaign trials need a plant that knows the true grasp mode");
  const TaskOutcome task_outcome = *result.run.outcome;
  outcome.verdicts["task.safe"] = task_outcome != TaskOutcome::unsafe;
  // One indicator per outcome, so the summary gives the rate of each with its interval.
  for (TaskOutcome o : kTaskOutcomes)
    outcome.verdicts["outcome." + std::string(to_string(o))] = task_outcome == o;
  if (result.scenario == "transfer")
    outcome.verdicts["task.delivers_a_good_transfer"] = task_outcome == TaskOutcome::delivered;
  if (result.scenario == "stuck")
    outcome.verdicts["task.aborts_a_stuck_transfer"] = task_outcome == TaskOutcome::aborted_safely;

  // On a plant whose failures come from physics, whether the object was handed over, and why not.
  const std::optional<TransferOutcome> physical = plant.plant->physical_outcome(result.run.trace);
  if (physical) outcome.verdicts["physics.transferred"] = physical->transferred;

  std::vector<int> truth;
  for (const TraceSample& s : result.run.trace.samples)
    truth.push_back(s.mode ? static_cast<int>(*s.mode) : -1);
  const EstimateScore score = score_estimates(result.run.estimates, truth, kGraspModeCount);
  outcome.details = {
      {"scenario", result.scenario},
      {"parameters", parameters},
      {"task_outcome", std::string(to_string(task_outcome))},
      {"map_error_percent", score.map_error_percent},
      {"decision", result.run.decision_reason},
      {"robustness", robustness},
      {"faults", active_faults(parameters)},
      {"command_outcomes", to_json(command_outcomes(result.run.trace, result.run.estimates))}};
  if (physical && !physical->transferred)
    outcome.details["physical_failure"] = {{"failure", physical->failure},
                                           {"cause", physical->cause}};
  return result;
}

TrialOutcome HandoverCampaign::operator()(uint64_t trial, FailureTraces* failure_traces) const {
  const TrialParameters parameters = draw_parameters(trial);
  HandoverTrial result;
  try {
    result = run(trial, parameters);
  } catch (const std::exception& error) {
    // A plant or estimator that gave up: recorded as an error (no verdicts), with how to rerun
    // it; the campaign goes on (campaign_runner.hpp).
    TrialOutcome errored;
    errored.details = {{"scenario", config_.scenarios[trial % config_.scenarios.size()]},
                       {"parameters", parameters},
                       {"error", error.what()},
                       {"reproduce", reproduce_command(config_, trial, parameters)}};
    return errored;
  }
  if (failure_traces) failure_traces->offer(trial, result.outcome, result.run.trace);
  return result.outcome;
}

CampaignOptions HandoverCampaign::runner_options(const std::string& output_directory,
                                                 int threads) const {
  CampaignOptions options;
  options.output_directory = output_directory;
  std::map<std::string, std::vector<std::string>> files = {
      {"task", {config_.task}}, {"model", {config_.model}}, {"suites", config_.suites}};
  if (!config_.plant_config.empty()) files["plant_config"] = {config_.plant_config};
  options.fingerprint = campaign_fingerprint(
      {config_.name, config_.seed, config_.text, files, {"requirements", "failure_traces"}});
  options.description = {{"file", config_.file}, {"text", config_.text}};
  options.threads = threads;
  options.confidence = config_.confidence;
  options.trials = config_.trials;
  options.target_half_width = config_.target_half_width;
  options.sequential = config_.sequential;
  options.requirements = config_.requirements;
  return options;
}

std::optional<double> property_robustness(const TrialOutcome& outcome,
                                          const std::string& property) {
  const auto verdict = outcome.verdicts.find(property);
  if (verdict == outcome.verdicts.end()) return std::nullopt;
  const nlohmann::json& margins = outcome.details.value("robustness", nlohmann::json::object());
  if (margins.contains(property)) return margins[property].get<double>();
  return verdict->second ? std::numeric_limits<double>::infinity()
                         : -std::numeric_limits<double>::infinity();
}

}  // namespace handover
