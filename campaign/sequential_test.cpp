#include "campaign/sequential_test.hpp"

#include <cmath>
#include <stdexcept>

namespace handover {

std::string to_string(SequentialDecision decision) {
  switch (decision) {
    case SequentialDecision::continue_testing:
      return "continue";
    case SequentialDecision::accept_null:
      return "accept_h0";
    case SequentialDecision::accept_alternative:
      return "accept_h1";
  }
  return "unknown";
}

SequentialProbabilityRatioTest::SequentialProbabilityRatioTest(const SequentialTestOptions& options)
    : options_(options) {
  const double null_probability = options.threshold + options.indifference;
  const double alternative_probability = options.threshold - options.indifference;
  if (!(options.indifference > 0.0 && alternative_probability > 0.0 && null_probability < 1.0)) {
    throw std::invalid_argument(
        "sequential test needs 0 < threshold - indifference < threshold + indifference < 1");
  }
  if (!(options.alpha > 0.0 && options.alpha < 0.5 && options.beta > 0.0 && options.beta < 0.5)) {
    throw std::invalid_argument("sequential test needs alpha and beta in (0, 0.5)");
  }
  success_step_ = std::log(alternative_probability / null_probability);
  failure_step_ = std::log((1.0 - alternative_probability) / (1.0 - null_probability));
  accept_alternative_bound_ = std::log((1.0 - options.beta) / options.alpha);
  accept_null_bound_ = std::log(options.beta / (1.0 - options.alpha));
}

SequentialDecision SequentialProbabilityRatioTest::add(bool success) {
  if (decision_ != SequentialDecision::continue_testing) return decision_;
  ++trials_;
  if (success) ++successes_;
  log_likelihood_ratio_ += success ? success_step_ : failure_step_;
  if (log_likelihood_ratio_ >= accept_alternative_bound_) {
    decision_ = SequentialDecision::accept_alternative;
  } else if (log_likelihood_ratio_ <= accept_null_bound_) {
    decision_ = SequentialDecision::accept_null;
  }
  return decision_;
}

}  // namespace handover
