#include "properties/counterexample.hpp"

#include <cmath>
#include <sstream>

#include "campaign/shrink.hpp"
#include "core/csv.hpp"

namespace handover {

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
                                                   const KeptFailures& failures, bool shrink,
                                                   const std::string& property) {
  std::optional<Counterexample> worst;
  if (const auto found = failures.worst_of(property)) {
    const auto& [name, failure] = *found;
    worst = Counterexample{};
    worst->trial = failure.rank.trial;
    worst->property = name;
    worst->scenario = failure.scenario;
    if (std::isfinite(failure.rank.robustness)) worst->robustness = failure.rank.robustness;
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
