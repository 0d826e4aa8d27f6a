#include "campaign/campaign_junit.hpp"

#include <cstdio>

#include "campaign/trial_log.hpp"
#include "core/csv.hpp"

namespace handover {
namespace {

// "192 of 200 trials held it (estimate 0.9600, 95% interval [0.9227, 0.9826])".
std::string counts(uint64_t successes, uint64_t trials, double estimate,
                   const ProbabilityInterval& interval, double confidence) {
  char text[160];
  std::snprintf(text, sizeof text,
                "%llu of %llu trials held it (estimate %.4f, %g%% interval [%.4f, %.4f])",
                static_cast<unsigned long long>(successes), static_cast<unsigned long long>(trials),
                estimate, 100.0 * confidence, interval.lower, interval.upper);
  return text;
}

// "mean 1.69 over 20 trials (95% interval [1.43, 1.94])", of a requirement on a mean.
std::string mean_over(const RequirementResult& result, double confidence) {
  char text[160];
  std::snprintf(text, sizeof text, "mean %.2f over %llu trials (%g%% interval [%.2f, %.2f])",
                result.estimate, static_cast<unsigned long long>(result.trials), 100.0 * confidence,
                result.interval.lower, result.interval.upper);
  return text;
}

// A failure's body: the counts, then the worst counterexample when there is one.
std::string failure_text(const std::string& counted, const std::string& counterexample) {
  return counted + "\n" + (counterexample.empty() ? "No trial failed it." : counterexample) + "\n";
}

JUnitTestCase requirement_case(const std::string& name, const RequirementResult& result,
                               double confidence, const CounterexampleText& counterexample) {
  JUnitTestCase c;
  c.name = result.name();
  c.classname = name;
  const std::string explanation = result.explanation(confidence);
  const std::string counted =
      result.trials == 0 ? "No trial reported " + result.requirement.property + "."
      : result.of_mean
          ? mean_over(result, confidence)
          : counts(result.successes, result.trials, result.estimate, result.interval, confidence);
  if (result.verdict == RequirementVerdict::met) {
    c.text = explanation + "\n" + counted + "\n";
    return c;
  }
  c.result = JUnitTestCase::Result::failure;
  c.type = to_string(result.verdict);
  c.message = explanation;
  // A mean fails as a whole, not in a trial.
  c.text = result.of_mean ? counted + "\n"
                          : failure_text(counted, counterexample(result.requirement.property));
  return c;
}

JUnitTestCase property_case(const std::string& name, const PropertyEstimate& estimate,
                            double confidence, const CounterexampleText& counterexample) {
  JUnitTestCase c;
  c.name = estimate.property;
  c.classname = name;
  const std::string counted =
      counts(estimate.successes, estimate.trials, estimate.estimate, estimate.interval, confidence);
  if (estimate.successes == estimate.trials || is_indicator(estimate.property)) {
    c.text = counted + (is_indicator(estimate.property)
                            ? "\nAn indicator (how trials ended), not a requirement.\n"
                            : "\n");
    return c;
  }
  c.result = JUnitTestCase::Result::failure;
  c.type = "failed_in_trials";
  c.message = "failed in " + std::to_string(estimate.trials - estimate.successes) + " of " +
              std::to_string(estimate.trials) + " trials";
  c.text = failure_text(counted, counterexample(estimate.property));
  return c;
}

}  // namespace

JUnitTestSuite campaign_junit(const std::string& name, const CampaignSummary& summary,
                              const CounterexampleText& counterexample) {
  JUnitTestSuite suite;
  suite.name = name;
  suite.time_s = summary.timing.wall_time_s;
  suite.properties = {{"fingerprint", summary.fingerprint},
                      {"plan", summary.plan.description},
                      {"trials", std::to_string(summary.trials)},
                      {"confidence", format_number(summary.confidence)}};
  for (const RequirementResult& result : summary.requirements)
    suite.cases.push_back(requirement_case(name, result, summary.confidence, counterexample));
  if (summary.requirements.empty())
    for (const PropertyEstimate& estimate : summary.properties)
      suite.cases.push_back(property_case(name, estimate, summary.confidence, counterexample));
  for (const TrialError& error : summary.errors) {
    JUnitTestCase c;
    c.name = "trial " + std::to_string(error.index);
    c.classname = name;
    c.result = JUnitTestCase::Result::error;
    c.type = "trial_threw";
    c.message = error.message;
    c.text = error.message + "\n" +
             (error.reproduce.empty() ? "" : "Reproduce: " + error.reproduce + "\n");
    suite.cases.push_back(c);
  }
  return suite;
}

}  // namespace handover
