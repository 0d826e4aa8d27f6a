#pragma once
// Wald's sequential probability ratio test on Bernoulli outcomes, fed one outcome at a time:
//   H0: p ≥ θ + δ  (the property holds often enough)  against  H1: p ≤ θ - δ,
// with an indifference region (θ - δ, θ + δ) where either answer is acceptable. α bounds the
// chance of accepting H1 when p = θ + δ, β the chance of accepting H0 when p = θ - δ
// (Wald's bounds, approximately; the test is open-ended, cap it with a trial budget).
#include <cstdint>
#include <string>

namespace handover {

struct SequentialTestOptions {
  double threshold = 0.9;      // θ
  double indifference = 0.05;  // δ, half-width of the indifference region
  double alpha = 0.05;         // P(accept H1 | p = θ + δ)
  double beta = 0.05;          // P(accept H0 | p = θ - δ)
};

enum class SequentialDecision { continue_testing, accept_null, accept_alternative };

// "continue", "accept_h0" or "accept_h1", as written to summaries.
std::string to_string(SequentialDecision decision);

class SequentialProbabilityRatioTest {
 public:
  // Throws std::invalid_argument unless 0 < θ - δ < θ + δ < 1 and α, β ∈ (0, 1/2).
  explicit SequentialProbabilityRatioTest(const SequentialTestOptions& options);

  // Adds one outcome (true: the property held). After a decision further outcomes are ignored,
  // so the decision and the trial it was taken at stay fixed.
  SequentialDecision add(bool success);

  SequentialDecision decision() const { return decision_; }
  uint64_t trials() const { return trials_; }
  uint64_t successes() const { return successes_; }
  double log_likelihood_ratio() const { return log_likelihood_ratio_; }
  const SequentialTestOptions& options() const { return options_; }

 private:
  SequentialTestOptions options_;
  // log(p1/p0) per success and log((1-p1)/(1-p0)) per failure, p0 = θ + δ, p1 = θ - δ.
  double success_step_;
  double failure_step_;
  double accept_alternative_bound_;    // log((1-β)/α)
  double accept_null_bound_;           // log(β/(1-α))
  double log_likelihood_ratio_ = 0.0;  // log of P(outcomes | p1) / P(outcomes | p0)
  uint64_t trials_ = 0;
  uint64_t successes_ = 0;
  SequentialDecision decision_ = SequentialDecision::continue_testing;
};

}  // namespace handover
