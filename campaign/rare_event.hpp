#pragma once
// The probability of a rare failure of a black-box simulation, by cross-entropy importance
// sampling (Rubinstein & Kroese, "The Cross-Entropy Method", 2004; de Boer et al., "A Tutorial
// on the Cross-Entropy Method", Ann. Oper. Res. 134, 2005).
//
// The random inputs the search may steer are independent: each a standard normal variate z (the
// caller maps it to its parameter, e.g. u = Φ(z) for a uniform one) or a category with given
// nominal probabilities (a scenario, one of a list of values, whether a fault comes at all). The
// simulation's other randomness is drawn afresh per sample from its own distribution. A sample
// fails when its score (a property's robustness) is negative.
//
// Stages fit a sampling density g, starting from equally likely categories and the nominal
// Gaussians, to the samples below a level that falls stage by stage to 0:
// each stage's level is the `elite_share` quantile of its scores, and g is the maximum-likelihood
// fit to its elite samples, a Gaussian per continuous input (its σ widened by `sigma_inflation`)
// and the frequencies per categorical one. Above level 0 the elites are the lowest scores as
// drawn, which steers toward the failures; at level 0 they are the failing samples weighted by
// f/q, which fits the failure region under the nominal (the cross-entropy optimum). Categories get
// their own probabilities rather than a Gaussian over an index, because a failure region often
// takes several categories that are not neighbours (two of four scenarios), which one Gaussian
// cannot cover. A final stage of fresh samples from the defensive mixture q = α f + (1 − α) g (f
// the nominal) gives the unbiased estimate
//   p̂ = mean of 1{score < 0} f(x) / q(x).
// The weights are at most 1/α, so the variance is finite whatever the fit; the interval is the
// Student-t interval of that mean (the central limit theorem over the final stage's independent
// samples), to be trusted when the final stage has many failures and the effective sample size
// (reported) is not small. A part of the failure region g misses is reached only through the
// nominal share α, with weights near 1/α: its contribution is unbiased but makes the interval
// wide, which is how such a miss shows.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/config_schema.hpp"

namespace handover {

struct RareEventOptions {
  uint64_t seed = 1;
  uint64_t samples_per_stage = 1000;
  double elite_share = 0.1;      // ρ: the share of a stage's samples at or below its level
  double smoothing = 0.7;        // the new density: smoothing · fit + (1 − smoothing) · old
  double defensive_share = 0.1;  // α: the nominal's share of every stage's sampling mixture
  // Each fit's σ is widened by this factor. A fit to samples of a density narrower than the
  // failure region underestimates its spread, stage after stage; sampling narrower than the
  // target makes the weights heavy-tailed, the estimate low and its interval too short (on a
  // three-dimensional corner of probability 1e-5, the problem and seeds of
  // tests/campaign/test_rare_event.cpp's coverage test, the 95 % interval held the truth for 1 of
  // 200 seeds at 1.0, for 191 at 1.5).
  double sigma_inflation = 1.5;
  // No category's fitted probability falls below this (before renormalising): a category no
  // elite has shown yet is not known to be harmless, and one the fit dropped is never seen again.
  double category_floor = 0.01;
  uint64_t max_stages = 15;  // fitting stages before the final one
  uint64_t final_samples = 2000;
  double confidence = 0.95;
};
// The `rare_event:` section of a campaign file (the seed is the campaign's).
const ConfigSchema<RareEventOptions>& rare_event_options_schema();

// One steered input: a standard normal variate (no categories), or a category index in
// [0, categories) with these nominal probabilities.
struct RareEventInput {
  std::string name;
  std::vector<double> categories;
};

// The sampling density of one input: N(mean, sigma²), or the probabilities of its categories.
struct RareEventMarginal {
  double mean = 0.0;
  double sigma = 1.0;
  std::vector<double> probabilities;
};

struct RareEventStage {
  double level = 0.0;  // the elite_share quantile of the stage's scores, at least 0
  uint64_t samples = 0;
  uint64_t failures = 0;                   // samples with a negative score
  std::vector<RareEventMarginal> density;  // g after this stage, per input
};

struct RareEventSummary {
  double probability = 0.0;          // p̂
  double lower = 0.0, upper = 0.0;   // interval at options.confidence, cut to [0, 1]
  double relative_half_width = 0.0;  // (upper − lower) / 2 / p̂; +inf when p̂ = 0
  uint64_t simulations = 0;          // every score evaluated, the fitting stages' included
  uint64_t final_samples = 0;
  uint64_t final_failures = 0;
  double effective_sample_size = 0.0;  // (Σw)² / Σw² over the final stage's failures
  bool reached_failures = false;       // a fitting stage's level came down to 0
  std::vector<RareEventStage> stages;
  // Simulations plain Monte Carlo would need for the same relative half-width at p̂ (normal
  // approximation of the binomial): z² (1 − p̂) / (p̂ · h²).
  double plain_monte_carlo_simulations = 0.0;
};

// Scores a batch of points (one value per input: z, or the category index). `first` is the
// running index of the batch's first sample over the whole estimate, so sample `first + i` can
// draw the rest of its randomness from a stream of its own; the batch may run in parallel.
using BatchScore = std::function<std::vector<double>(const std::vector<std::vector<double>>& points,
                                                     uint64_t first)>;

// Called after each fitting stage with the stage's record and the simulations so far.
using RareEventProgress = std::function<void(const RareEventStage&, uint64_t simulations)>;

// Throws std::invalid_argument for no input, a category list that is not a distribution, or
// options out of range, and std::runtime_error when a stage's level is +inf (more than 1 − ρ of
// the samples hold without a finite margin, so there is nothing to steer toward) or a score is
// NaN.
RareEventSummary estimate_rare_event_probability(const std::vector<RareEventInput>& inputs,
                                                 const BatchScore& score,
                                                 const RareEventOptions& options,
                                                 const RareEventProgress& progress = {});

}  // namespace handover
