#include "properties/kept_failures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace handover {
namespace {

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

std::vector<std::pair<std::string, FailureRank>> rank_failures(const CampaignConfig& config,
                                                               uint64_t trial,
                                                               const TrialOutcome& outcome) {
  std::vector<std::pair<std::string, FailureRank>> failures;
  if (!any_requirement_failed(outcome)) return failures;
  const nlohmann::json& details = outcome.details;
  const double distance = distance_from_nominal(
      config, details.value("parameters", nlohmann::json::object()).get<TrialParameters>());
  const nlohmann::json robustness = details.value("robustness", nlohmann::json::object());
  for (const auto& [property, holds] : outcome.verdicts) {
    if (holds || is_indicator(property)) continue;
    const double value = robustness.contains(property) ? robustness[property].get<double>()
                                                       : -std::numeric_limits<double>::infinity();
    failures.push_back({property, {value, distance, trial}});
  }
  return failures;
}

KeptFailures::KeptFailures(const CampaignConfig& config, KeptFailureCounts counts)
    : config_(config), counts_(counts) {}

bool KeptFailures::add(uint64_t trial, const TrialOutcome& outcome) {
  const auto failures = rank_failures(config_, trial, outcome);
  if (failures.empty()) return false;
  ++failing_trials_;
  bool kept = false;
  const std::string scenario = outcome.details.value("scenario", "");
  // The lists hold at least the worst failure of each property, for the counterexample, even
  // when no trace is kept for it.
  const size_t listed = std::max<size_t>(counts_.worst_per_property, 1);
  for (const auto& [property, rank] : failures) {
    std::vector<Failure>& list = worst_[property];
    const auto place =
        std::upper_bound(list.begin(), list.end(), rank,
                         [](const FailureRank& r, const Failure& f) { return r < f.rank; });
    const size_t position = static_cast<size_t>(place - list.begin());
    if (position >= listed) continue;
    list.insert(place, {rank, scenario});
    if (list.size() > listed) list.pop_back();
    if (position < counts_.worst_per_property) kept = true;
  }
  const size_t first = counts_.first_failures.value_or(std::numeric_limits<size_t>::max());
  if (first > 0 && (first_.size() < first || trial < *first_.rbegin())) {
    first_.insert(trial);
    if (first_.size() > first) first_.erase(std::prev(first_.end()));
    kept = true;
  }
  return kept;
}

std::optional<std::pair<std::string, KeptFailures::Failure>> KeptFailures::worst_of(
    const std::string& property) const {
  std::optional<std::pair<std::string, Failure>> worst;
  for (const auto& [name, list] : worst_) {
    if (list.empty() || (!property.empty() && name != property)) continue;
    // Among equal ranks (one trial failing several properties alike) the first name wins.
    if (!worst || list.front().rank < worst->second.rank) worst.emplace(name, list.front());
  }
  return worst;
}

std::set<uint64_t> KeptFailures::trials() const {
  std::set<uint64_t> trials = first_;
  for (const auto& [name, list] : worst_)
    for (size_t i = 0; i < std::min(list.size(), counts_.worst_per_property); ++i)
      trials.insert(list[i].rank.trial);
  return trials;
}

}  // namespace handover
