#include "properties/counterexample.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "campaign/shrink.hpp"
#include "core/csv.hpp"

namespace handover {
namespace {

// How far a trial's faults and mismatches are from the nominal case: the sum over the
// parameters that have a nominal value of |value − nominal| over the width of their range.
double distance_from_nominal(const CampaignConfig& config, const TrialParameters& parameters) {
  double distance = 0.0;
  for (const auto& [name, distribution] : config.parameters) {
    const auto value = parameters.find(name);
    if (!distribution.nominal() || value == parameters.end()) continue;
    const double width = distribution.upper() - distribution.lower();
    if (width > 0.0 && std::isfinite(width))
      distance += std::abs(value->second - *distribution.nominal()) / width;
  }
  return distance;
}

}  // namespace

std::string reproduce_command(const CampaignConfig& config, uint64_t trial,
                              const TrialParameters& p) {
  std::ostringstream command;
  command << "handover campaign " << config.file << " --trial " << trial;
  for (const auto& [name, value] : p) command << " --set " << name << '=' << format_number(value);
  command << " --trace trial_" << trial << ".csv";
  return command.str();
}

std::string describe(const Counterexample& c) {
  std::ostringstream text;
  text << "Worst counterexample: trial " << c.trial << " (" << c.scenario << ") fails "
       << c.property;
  if (c.robustness) text << " with robustness " << *c.robustness;
  if (c.evaluations > 0)
    text << "; shrunk in " << c.evaluations << " runs to:";
  else
    text << "; its parameters:";
  for (const auto& [name, value] : c.minimal) text << ' ' << name << '=' << value;
  text << "\nReproduce: " << c.reproduce;
  return text.str();
}

nlohmann::json Counterexample::to_json() const {
  return {
      {"trial", trial},
      {"property", property},
      {"scenario", scenario},
      {"robustness_at_start", robustness ? nlohmann::json(*robustness) : nlohmann::json(nullptr)},
      {"original_parameters", original},
      {"minimal_parameters", minimal},
      {"shrink_evaluations", evaluations},
      {"reproduce", reproduce}};
}

std::optional<Counterexample> worst_counterexample(const HandoverCampaign& campaign,
                                                   const std::vector<TrialRecord>& records,
                                                   bool shrink, const std::string& only) {
  std::optional<Counterexample> worst;
  // Lowest robustness first; among equals (every boolean failure is −∞), the trial nearest the
  // nominal case; then the lowest index.
  std::pair<double, double> worst_key{std::numeric_limits<double>::infinity(), 0.0};
  for (const TrialRecord& record : records)
    for (const auto& [property, holds] : record.outcome.verdicts) {
      if (holds || is_indicator(property) || (!only.empty() && property != only)) continue;
      const nlohmann::json& robustness = record.outcome.details["robustness"];
      // A failure without a finite margin (a boolean one) ranks as the worst of all.
      const double value = robustness.contains(property) ? robustness[property].get<double>()
                                                         : -std::numeric_limits<double>::infinity();
      const std::pair<double, double> key{
          value,
          distance_from_nominal(campaign.config(),
                                record.outcome.details["parameters"].get<TrialParameters>())};
      if (worst && !(key < worst_key)) continue;
      worst_key = key;
      worst = Counterexample{};
      worst->trial = record.index;
      worst->property = property;
      worst->scenario = record.outcome.details["scenario"].get<std::string>();
      if (std::isfinite(value)) worst->robustness = value;
    }
  if (!worst) return worst;
  worst->original = campaign.draw_parameters(worst->trial);
  worst->minimal = worst->original;
  if (shrink) {
    std::vector<ShrinkParameter> movable;
    for (const auto& [name, distribution] : campaign.config().parameters) {
      if (!distribution.nominal()) continue;
      movable.push_back({name, worst->original.at(name), *distribution.nominal(),
                         distribution.lower(), distribution.upper()});
    }
    auto with = [&](const std::vector<double>& values) {
      TrialParameters p = worst->original;
      for (size_t i = 0; i < movable.size(); ++i) p[movable[i].name] = values[i];
      return p;
    };
    auto fails = [&](const std::vector<double>& values) {
      const auto verdicts = campaign.run(worst->trial, with(values)).outcome.verdicts;
      auto verdict = verdicts.find(worst->property);
      return verdict != verdicts.end() && !verdict->second;
    };
    if (!movable.empty()) {
      ShrinkOptions options;
      options.max_evaluations = 200;
      const ShrinkSummary summary = shrink_failure(movable, fails, options);
      std::vector<double> values;
      for (const ShrinkParameter& p : summary.parameters) values.push_back(p.value);
      worst->minimal = with(values);
      worst->evaluations = summary.evaluations;
    }
  }
  worst->reproduce = reproduce_command(campaign.config(), worst->trial, worst->minimal);
  return worst;
}

}  // namespace handover
