#include "properties/campaign_rare_event.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "campaign/trial_executor.hpp"

namespace handover {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(4) << value;
  return out.str();
}

}  // namespace

CampaignInputs::CampaignInputs(const CampaignConfig& config) : config_(config) {
  const auto add = [&](Kind kind, const std::string& parameter, const std::string& name,
                       std::vector<double> categories) {
    inputs_.push_back({name, std::move(categories)});
    kinds_.push_back(kind);
    parameters_.push_back(parameter);
  };
  const size_t scenarios = config.scenarios.size();
  if (scenarios > 1)
    add(Kind::scenario, "", "scenario", std::vector<double>(scenarios, 1.0 / scenarios));
  for (const auto& [name, distribution] : config.parameters) {
    if (const std::optional<double> p = distribution.gate_probability(); p && *p > 0 && *p < 1)
      add(Kind::gate, name, name + ".gate", {*p, 1.0 - *p});
    if (distribution.continuous()) add(Kind::draw, name, name, {});
    if (const size_t n = distribution.choices(); n > 1)
      add(Kind::draw, name, name, std::vector<double>(n, 1.0 / n));
  }
}

std::vector<std::string> CampaignInputs::names() const {
  std::vector<std::string> names;
  for (const RareEventInput& input : inputs_) names.push_back(input.name);
  return names;
}

uint64_t CampaignInputs::trial(const std::vector<double>& x, uint64_t sample) const {
  const uint64_t scenario =
      !kinds_.empty() && kinds_.front() == Kind::scenario ? static_cast<uint64_t>(x.front()) : 0;
  return config_.scenarios.size() * sample + scenario;
}

TrialParameters CampaignInputs::parameters(const std::vector<double>& x) const {
  TrialParameters parameters;
  for (const auto& [name, distribution] : config_.parameters) {
    const std::optional<double> p = distribution.gate_probability();
    bool drawn = !p || *p > 0.0;  // a gate not steered is always open or always shut
    double input = 0.0;
    for (size_t i = 0; i < inputs_.size(); ++i) {
      if (parameters_[i] != name) continue;
      if (kinds_[i] == Kind::gate) drawn = x[i] == 0.0;
      if (kinds_[i] == Kind::draw) input = x[i];
    }
    parameters[name] = distribution.value_at(drawn, input);
  }
  return parameters;
}

std::string CampaignInputs::describe(size_t i, const RareEventMarginal& marginal) const {
  std::ostringstream out;
  out << inputs_[i].name << ": ";
  if (kinds_[i] == Kind::gate) {
    out << "drawn " << number(marginal.probabilities[0]) << " (nominal "
        << number(inputs_[i].categories[0]) << ")";
    return out.str();
  }
  if (marginal.probabilities.empty()) {
    out << "z ~ N(" << number(marginal.mean) << ", " << number(marginal.sigma) << "²), "
        << number(config_.parameters.at(parameters_[i]).value_at(true, marginal.mean))
        << " at its mean";
    return out.str();
  }
  for (size_t c = 0; c < marginal.probabilities.size(); ++c)
    out << (c ? ", " : "")
        << (kinds_[i] == Kind::scenario
                ? config_.scenarios[c]
                : number(config_.parameters.at(parameters_[i]).value_at(true, c)))
        << " " << number(marginal.probabilities[c]);
  return out.str();
}

nlohmann::json CampaignRareEvent::to_json() const {
  nlohmann::json stages = nlohmann::json::array();
  for (const RareEventStage& stage : summary.stages) {
    nlohmann::json density = nlohmann::json::array();
    for (size_t i = 0; i < stage.density.size(); ++i) {
      const RareEventMarginal& m = stage.density[i];
      density.push_back(
          m.probabilities.empty()
              ? nlohmann::json{{"input", inputs[i]}, {"mean", m.mean}, {"sigma", m.sigma}}
              : nlohmann::json{{"input", inputs[i]}, {"probabilities", m.probabilities}});
    }
    stages.push_back({{"level", stage.level},
                      {"samples", stage.samples},
                      {"failures", stage.failures},
                      {"density", density}});
  }
  return {{"property", property},
          {"method", "cross-entropy importance sampling, defensive mixture"},
          {"inputs", inputs},
          {"failure_region", failure_region},
          {"probability", summary.probability},
          {"interval", {summary.lower, summary.upper}},
          {"relative_half_width", std::isfinite(summary.relative_half_width)
                                      ? nlohmann::json(summary.relative_half_width)
                                      : nlohmann::json(nullptr)},
          {"simulations", summary.simulations},
          {"final_samples", summary.final_samples},
          {"final_failures", summary.final_failures},
          {"effective_sample_size", summary.effective_sample_size},
          {"reached_failures", summary.reached_failures},
          {"plain_monte_carlo_simulations", summary.plain_monte_carlo_simulations},
          {"errored", errored},
          {"wall_time_s", wall_time_s},
          {"stages", stages}};
}

std::string CampaignRareEvent::table() const {
  std::ostringstream out;
  out << "stage  level      failing\n";
  for (size_t s = 0; s < summary.stages.size(); ++s)
    out << std::left << std::setw(7) << s << std::setw(11) << number(summary.stages[s].level)
        << summary.stages[s].failures << " of " << summary.stages[s].samples << "\n";
  out << std::setw(18) << "final" << summary.final_failures << " of " << summary.final_samples
      << "\n";
  out << "P(" << property << " fails) = " << number(summary.probability) << ", "
      << number(100.0 * confidence) << " % interval [" << number(summary.lower) << ", "
      << number(summary.upper) << "], relative half-width "
      << number(100.0 * summary.relative_half_width) << " %, from " << summary.simulations
      << " simulations in " << number(wall_time_s) << " s (" << errored << " errored)";
  if (summary.plain_monte_carlo_simulations > 0.0)
    out << "; plain Monte Carlo would need about " << number(summary.plain_monte_carlo_simulations)
        << " for that width ("
        << number(summary.plain_monte_carlo_simulations / static_cast<double>(summary.simulations))
        << "x as many)";
  out << "\n";
  out << "Where the failures are (the last fitted density, per input):\n";
  for (const std::string& line : failure_region) out << "  " << line << "\n";
  if (!summary.reached_failures)
    out << "No fitting stage reached the failures (max_stages): the estimate is unbiased but its "
           "interval rests on few failing samples.\n";
  return out.str();
}

CampaignRareEvent estimate_failure_probability(const HandoverCampaign& campaign,
                                               const std::string& property, int threads,
                                               const RareEventProgress& progress) {
  campaign.check_property_name(property);
  const CampaignConfig& config = campaign.config();
  const CampaignInputs inputs(config);
  CampaignRareEvent result;
  result.property = property;
  result.inputs = inputs.names();

  // Point i of the batch under way runs as the executor's trial i, sample batch_first + i.
  const std::vector<std::vector<double>>* batch = nullptr;
  uint64_t batch_first = 0;
  std::atomic<uint64_t> errored = 0;
  ThreadTrialExecutor executor(threads, [&](uint64_t i) {
    const std::vector<double>& x = (*batch)[i];
    try {
      return campaign.run(inputs.trial(x, batch_first + i), inputs.parameters(x)).outcome;
    } catch (const std::exception&) {
      ++errored;
      return TrialOutcome{};  // no verdicts: counted as failing below
    }
  });
  const BatchScore score = [&](const std::vector<std::vector<double>>& points, uint64_t first) {
    batch = &points;
    batch_first = first;
    std::vector<double> scores;
    for (const TrialOutcome& outcome : run_trials_in_order(executor, points.size()))
      scores.push_back(outcome.verdicts.empty()
                           ? -std::numeric_limits<double>::infinity()
                           : property_robustness(outcome, property)
                                 .value_or(std::numeric_limits<double>::infinity()));
    return scores;
  };
  const auto start = std::chrono::steady_clock::now();
  result.summary =
      estimate_rare_event_probability(inputs.inputs(), score, config.rare_event, progress);
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.errored = errored;
  if (!result.summary.stages.empty())
    for (size_t i = 0; i < inputs.inputs().size(); ++i)
      result.failure_region.push_back(inputs.describe(i, result.summary.stages.back().density[i]));
  result.confidence = config.rare_event.confidence;
  return result;
}

}  // namespace handover
