#pragma once
// Falsification in the manner of S-TaLiRo and Breach: search the box of a campaign's parameters
// for the values that bring a property's robustness lowest, a negative one being a failure
// found. One interface over several optimisers: seeded uniform sampling, a local compass search
// (uniform samples, then coordinate moves from the best) and pagmo2's global optimisers.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace handover {

struct FalsificationBound {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
};

enum class Optimiser {
  uniform,              // seeded uniform draws over the box, nothing else
  compass,              // `samples` uniform draws, then a compass search from the best
  cmaes,                // pagmo2: covariance-matrix adaptation evolution strategy
  xnes,                 // pagmo2: exponential natural evolution strategies
  simulated_annealing,  // pagmo2: Corana's simulated annealing
  de,                   // pagmo2: differential evolution
  sade,                 // pagmo2: self-adaptive differential evolution (jDE)
  pso,                  // pagmo2: particle swarm (pso_gen, its population evaluated in batches)
};

const std::vector<Optimiser>& all_optimisers();
std::string to_string(Optimiser optimiser);
// Throws std::invalid_argument naming the known optimisers.
Optimiser parse_optimiser(const std::string& name);

struct FalsificationOptions {
  Optimiser optimiser = Optimiser::compass;
  uint64_t seed = 1;
  uint64_t samples = 20;           // compass: uniform draws over the box before the local search
  uint64_t max_evaluations = 100;  // the simulation budget: calls to the objective in all
  uint64_t population = 10;        // pagmo2's population; uniform draws go in batches this size
  double initial_step = 0.25;      // compass step, as a share of each parameter's range
  double tolerance = 1e-3;         // stop when the step falls below this share of the range
  bool stop_at_failure = false;    // stop at the first negative robustness
};

struct FalsificationSummary {
  std::vector<double> best;  // the parameters (in the bounds' order) of the lowest robustness
  double robustness = 0.0;   // there
  uint64_t evaluations = 0;
  // Evaluations up to and including the first negative robustness, in the search's order.
  std::optional<uint64_t> first_failure;
  bool falsified() const { return robustness < 0.0; }
};

// Robustness of one point, or of a batch of points (which may be evaluated in parallel; the
// results come back in the batch's order). Either may return ±inf; NaN is an error.
using Robustness = std::function<double(const std::vector<double>&)>;
using BatchRobustness = std::function<std::vector<double>(const std::vector<std::vector<double>>&)>;

// Minimises `robustness` over the box; throws std::invalid_argument for an empty or reversed
// bound or a NaN robustness. The same seed gives the same search, whatever order a batch is
// evaluated in.
FalsificationSummary minimise_robustness(const std::vector<FalsificationBound>& box,
                                         const Robustness& robustness,
                                         const FalsificationOptions& options = {});
FalsificationSummary minimise_batch_robustness(const std::vector<FalsificationBound>& box,
                                               const BatchRobustness& robustness,
                                               const FalsificationOptions& options = {});

}  // namespace handover
