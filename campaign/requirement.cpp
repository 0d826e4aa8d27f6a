#include "campaign/requirement.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/csv.hpp"

namespace handover {
namespace {

// A probability with four decimals, a mean (a Fig. 14 percentage) with two.
int decimals(const RequirementResult& result) { return result.of_mean ? 2 : 4; }

// "the 95% interval [0.9227, 0.9826]", as the campaign's table shows it.
std::string describe_interval(const RequirementResult& result, double confidence) {
  char text[96];
  std::snprintf(text, sizeof text, "the %g%% interval [%.*f, %.*f]", 100.0 * confidence,
                decimals(result), result.interval.lower, decimals(result), result.interval.upper);
  return text;
}

// The verdict of the interval against the threshold; true when it is undecided.
bool decide(RequirementResult& result) {
  const double threshold = result.requirement.threshold;
  const ProbabilityInterval& interval = result.interval;
  const bool above = interval.lower >= threshold, below = interval.upper <= threshold;
  const bool at_least = result.requirement.bound == Requirement::Bound::at_least;
  if (at_least ? above : below) {
    result.verdict = RequirementVerdict::met;
  } else if (at_least ? interval.upper < threshold : interval.lower > threshold) {
    result.verdict = RequirementVerdict::violated;
  } else {
    result.verdict = RequirementVerdict::undecided;
    return true;
  }
  result.trials_to_decide = 0;
  return false;
}

void check_threshold(const Requirement& requirement, double low, double high) {
  if (!(requirement.threshold >= low && requirement.threshold <= high))
    throw std::invalid_argument("requirement on '" + requirement.property +
                                "': " + requirement.key() + " must lie in [" + format_number(low) +
                                ", " + format_number(high) + "], got " +
                                format_number(requirement.threshold));
}

}  // namespace

const char* to_string(RequirementVerdict verdict) {
  switch (verdict) {
    case RequirementVerdict::met:
      return "met";
    case RequirementVerdict::violated:
      return "violated";
    case RequirementVerdict::undecided:
      return "undecided";
  }
  return "?";
}

RequirementVerdict overall_verdict(const std::vector<RequirementResult>& results) {
  RequirementVerdict overall = RequirementVerdict::met;
  for (const RequirementResult& result : results) {
    if (result.verdict == RequirementVerdict::violated) return result.verdict;
    if (result.verdict == RequirementVerdict::undecided) overall = result.verdict;
  }
  return overall;
}

RequirementResult judge_requirement(const Requirement& requirement, uint64_t successes,
                                    uint64_t trials, uint64_t campaign_trials, double confidence) {
  check_threshold(requirement, 0.0, 1.0);
  if (trials > campaign_trials)
    throw std::invalid_argument("requirement on '" + requirement.property +
                                "': " + std::to_string(trials) + " trials reported it of only " +
                                std::to_string(campaign_trials));
  RequirementResult result;
  result.requirement = requirement;
  result.successes = successes;
  result.trials = trials;
  if (trials == 0) {
    result.estimate = std::numeric_limits<double>::quiet_NaN();
    return result;  // undecided, and no rate to extrapolate
  }
  result.estimate = static_cast<double>(successes) / static_cast<double>(trials);
  result.interval = clopper_pearson_interval(successes, trials, confidence);
  if (!decide(result)) return result;
  if (const std::optional<uint64_t> needed =
          clopper_pearson_trials_to_decide(result.estimate, requirement.threshold, confidence)) {
    // Undecided now, so the rate's interval at this n still holds the threshold: needed > n.
    // As campaign trials, ⌈more · campaign_trials / trials⌉ in integers (no rounding, no
    // overflow: the remainder's product is below trials · campaign_trials).
    const uint64_t more = *needed - trials;
    result.trials_to_decide =
        more / trials * campaign_trials + (more % trials * campaign_trials + trials - 1) / trials;
  }
  return result;
}

RequirementResult judge_mean_requirement(const Requirement& requirement,
                                         const std::vector<double>& values, double confidence,
                                         double low, double high) {
  check_threshold(requirement, low, high);
  const MeanInterval interval =
      clip_to_support(mean_confidence_interval(values, confidence), low, high);
  RequirementResult result;
  result.requirement = requirement;
  result.of_mean = true;
  result.trials = values.size();
  result.estimate = interval.mean;
  result.interval = {interval.lower, interval.upper};
  if (!decide(result)) return result;
  double squares = 0.0;
  for (double value : values) squares += (value - interval.mean) * (value - interval.mean);
  const double deviation = std::sqrt(squares / static_cast<double>(values.size() - 1));
  // Undecided now, so the interval at this n still holds the threshold: needed > n.
  if (const std::optional<uint64_t> needed =
          student_t_trials_to_decide(interval.mean, deviation, requirement.threshold, confidence))
    result.trials_to_decide = *needed - values.size();
  return result;
}

std::string RequirementResult::name() const {
  return requirement.property +
         (requirement.bound == Requirement::Bound::at_least ? " >= " : " <= ") +
         format_number(requirement.threshold);
}

std::string RequirementResult::explanation(double confidence) const {
  const std::string at = describe_interval(*this, confidence);
  const std::string threshold = format_number(requirement.threshold);
  const bool at_least = requirement.bound == Requirement::Bound::at_least;
  switch (verdict) {
    case RequirementVerdict::met:
      return "met: " + at + (at_least ? " lies at or above " : " lies at or below ") + threshold;
    case RequirementVerdict::violated:
      return "violated: " + at + (at_least ? " lies below " : " lies above ") + threshold;
    case RequirementVerdict::undecided:
      break;
  }
  if (trials == 0) return "undecided: no trial reported " + requirement.property;
  const char* at_this = of_mean ? " at this mean and spread" : " at this rate";
  return "undecided: " + at + " holds " + threshold + "; " +
         (trials_to_decide ? "about " + std::to_string(*trials_to_decide) +
                                 " more trials would decide it" + at_this
                           : "more trials" + std::string(at_this) + " cannot decide it");
}

nlohmann::json RequirementResult::to_json() const {
  return {{"property", requirement.property},
          {requirement.key(), requirement.threshold},
          {"estimate", trials > 0 ? nlohmann::json(estimate) : nlohmann::json(nullptr)},
          {"interval", {{"lower", interval.lower}, {"upper", interval.upper}}},
          {"verdict", to_string(verdict)},
          {"trials_to_decide",
           trials_to_decide ? nlohmann::json(*trials_to_decide) : nlohmann::json(nullptr)}};
}

std::string requirements_table(const std::vector<RequirementResult>& results, double confidence) {
  std::ostringstream report;
  size_t name_width = 11;
  for (const RequirementResult& result : results)
    name_width = std::max(name_width, result.name().size());
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %8s  %-16s  %s\n", static_cast<int>(name_width),
                "requirement", "estimate", "interval", "verdict");
  report << line;
  std::map<RequirementVerdict, int> counts;
  std::map<Requirement::Bound, int> bounds;
  for (const RequirementResult& result : results) {
    ++counts[result.verdict];
    ++bounds[result.requirement.bound];
    std::string verdict = to_string(result.verdict);
    const char* at_this = result.of_mean ? " at this mean and spread" : " at this rate";
    if (result.verdict == RequirementVerdict::undecided) {
      verdict += result.trials == 0 ? " (no trial reported it)"
                 : result.trials_to_decide
                     ? " (about " + std::to_string(*result.trials_to_decide) +
                           " more trials would decide it" + at_this + ")"
                     : " (more trials" + std::string(at_this) + " cannot decide it)";
    }
    const int digits = decimals(result);
    char estimate[32] = "-";
    if (result.trials > 0)
      std::snprintf(estimate, sizeof estimate, "%.*f", digits, result.estimate);
    char interval[64];
    std::snprintf(interval, sizeof interval, "[%.*f, %.*f]", digits, result.interval.lower, digits,
                  result.interval.upper);
    std::snprintf(line, sizeof line, "%-*s  %8s  %-16s  %s\n", static_cast<int>(name_width),
                  result.name().c_str(), estimate, interval, verdict.c_str());
    report << line;
  }
  // The rule of the bounds given (the handover campaigns' at_least, Fig. 14's at_most).
  char met[64];
  std::snprintf(met, sizeof met, "met: the %g%% interval's ", 100.0 * confidence);
  std::string meaning = met;
  if (bounds[Requirement::Bound::at_most] == 0)
    meaning += "lower bound is at least the threshold; violated: its upper bound is below it";
  else if (bounds[Requirement::Bound::at_least] == 0)
    meaning += "upper bound is at most the threshold; violated: its lower bound is above it";
  else
    meaning += "bounds lie on the threshold's required side; violated: they lie on the other";
  report << "Requirements: " << counts[RequirementVerdict::met] << " met, "
         << counts[RequirementVerdict::violated] << " violated, "
         << counts[RequirementVerdict::undecided] << " undecided (" << meaning << ")\n";
  return report.str();
}

std::vector<Requirement> read_requirements(const ConfigMap& parent, Range range) {
  const ConfigMap requirements = parent.map("requirements");
  std::vector<Requirement> found;
  for (const std::string& property : requirements.keys()) {
    const ConfigMap requirement = requirements.map(property);
    // Exactly one bound; with neither, at_least's error (and its "did you mean") is the one.
    if (requirement.has("at_most")) {
      if (requirement.has("at_least"))
        throw requirement.error("at_most", "give at_least or at_most, not both");
      found.push_back(
          {property, requirement.number("at_most", range), Requirement::Bound::at_most});
    } else {
      found.push_back({property, requirement.number("at_least", range)});
    }
    requirement.reject_unknown_keys();
  }
  if (found.empty())
    throw parent.error("requirements", "expected at least one requirement (or leave the key out)");
  return found;
}

}  // namespace handover
