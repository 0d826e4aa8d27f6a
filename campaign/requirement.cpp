#include "campaign/requirement.hpp"

#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/csv.hpp"

namespace handover {
namespace {

// "the 95% interval [0.9227, 0.9826]", as the campaign's table shows it.
std::string describe_interval(const ProbabilityInterval& interval, double confidence) {
  char text[96];
  std::snprintf(text, sizeof text, "the %g%% interval [%.4f, %.4f]", 100.0 * confidence,
                interval.lower, interval.upper);
  return text;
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
  if (!(requirement.threshold >= 0.0 && requirement.threshold <= 1.0))
    throw std::invalid_argument("requirement on '" + requirement.property +
                                "': " + requirement.key() + " must lie in [0, 1], got " +
                                format_number(requirement.threshold));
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
  const double threshold = requirement.threshold;
  const bool above = result.interval.lower >= threshold, below = result.interval.upper <= threshold;
  const bool at_least = requirement.bound == Requirement::Bound::at_least;
  if (at_least ? above : below) {
    result.verdict = RequirementVerdict::met;
    result.trials_to_decide = 0;
  } else if (at_least ? result.interval.upper < threshold : result.interval.lower > threshold) {
    result.verdict = RequirementVerdict::violated;
    result.trials_to_decide = 0;
  } else if (const std::optional<uint64_t> needed =
                 clopper_pearson_trials_to_decide(result.estimate, threshold, confidence)) {
    // Undecided now, so the rate's interval at this n still holds the threshold: needed > n.
    // As campaign trials, ⌈more · campaign_trials / trials⌉ in integers (no rounding, no
    // overflow: the remainder's product is below trials · campaign_trials).
    const uint64_t more = *needed - trials;
    result.trials_to_decide =
        more / trials * campaign_trials + (more % trials * campaign_trials + trials - 1) / trials;
  }
  return result;
}

std::string RequirementResult::name() const {
  return requirement.property +
         (requirement.bound == Requirement::Bound::at_least ? " >= " : " <= ") +
         format_number(requirement.threshold);
}

std::string RequirementResult::explanation(double confidence) const {
  const std::string at = describe_interval(interval, confidence);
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
  return "undecided: " + at + " holds " + threshold + "; " +
         (trials_to_decide ? "about " + std::to_string(*trials_to_decide) +
                                 " more trials would decide it at this rate"
                           : std::string("more trials at this rate cannot decide it"));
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

}  // namespace handover
