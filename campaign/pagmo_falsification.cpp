#include "campaign/pagmo_falsification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>
#include <string>

#include "core/random.hpp"

namespace handover {
namespace {

// Thrown through pagmo once the search is done, to stop an optimiser mid-generation.
struct SearchDone {};

std::vector<double> in_box(const std::vector<FalsificationBound>& box, const double* unit) {
  std::vector<double> x;
  for (size_t i = 0; i < box.size(); ++i)
    x.push_back(box[i].lower + std::clamp(unit[i], 0.0, 1.0) * (box[i].upper - box[i].lower));
  return x;
}

double finite(double robustness) {
  return std::clamp(robustness, -kInfiniteRobustnessStandIn, kInfiniteRobustnessStandIn);
}

// Evaluates unit-cube points on the search (so within its budget), in the points' order.
std::vector<double> evaluate(FalsificationSearch& search, const std::vector<double>& units) {
  const size_t dimension = search.box().size();
  std::vector<std::vector<double>> points;
  for (size_t at = 0; at < units.size(); at += dimension)
    points.push_back(in_box(search.box(), units.data() + at));
  if (search.done()) throw SearchDone{};
  std::vector<double> values = search.evaluate(points);
  if (values.size() < points.size() || search.done()) throw SearchDone{};
  std::transform(values.begin(), values.end(), values.begin(), finite);
  return values;
}

// The property's robustness as pagmo's single-objective problem over the unit cube. pagmo
// copies problems, so this holds the search by pointer; the search outlives the optimiser.
struct RobustnessProblem {
  FalsificationSearch* search = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& unit) const {
    return evaluate(*search, unit);
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const size_t dimension = search->box().size();
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

// A population's points as one batch of the search (which may evaluate them in parallel).
struct SearchBatch {
  FalsificationSearch* search = nullptr;

  pagmo::vector_double operator()(const pagmo::problem&, const pagmo::vector_double& units) const {
    return evaluate(*search, units);
  }
};

// The spread of the population's finite robustness: simulated annealing's starting
// temperature, so that it accepts worse points on the property's own scale (1 when none).
double robustness_spread(const pagmo::population& population) {
  std::vector<double> values;
  for (const pagmo::vector_double& f : population.get_f())
    if (std::abs(f[0]) < kInfiniteRobustnessStandIn) values.push_back(f[0]);
  if (values.size() < 2) return 1.0;
  double mean = 0.0;
  for (double v : values) mean += v / values.size();
  double variance = 0.0;
  for (double v : values) variance += (v - mean) * (v - mean) / (values.size() - 1);
  return variance > 0.0 ? std::sqrt(variance) : 1.0;
}

pagmo::algorithm make_algorithm(FalsificationSearch& search, const pagmo::population& population,
                                unsigned seed) {
  // Generations enough to spend the budget; the search stops the optimiser when it is spent.
  const auto generations = static_cast<unsigned>(
      std::min<uint64_t>(search.remaining(), std::numeric_limits<unsigned>::max()));
  const double tolerance = 1e-6;  // pagmo's default ftol and xtol: a stop, then a restart
  switch (search.options().optimiser) {
    case Optimiser::cmaes:
      return pagmo::algorithm(
          pagmo::cmaes(generations, -1, -1, -1, -1, 0.5, tolerance, tolerance, false, true, seed));
    case Optimiser::xnes:
      return pagmo::algorithm(
          pagmo::xnes(generations, -1, -1, -1, 0.5, tolerance, tolerance, false, true, seed));
    case Optimiser::simulated_annealing: {
      // One annealing, from the spread down to 1/100 of it, over the rest of the budget: bins
      // of 5 moves per parameter at each temperature.
      const unsigned bin = 5;
      const auto per_temperature = bin * search.box().size();
      const auto temperatures = static_cast<unsigned>(
          std::max<uint64_t>(1, std::min<uint64_t>(search.remaining() / per_temperature, 10000)));
      const double start = robustness_spread(population);
      return pagmo::algorithm(
          pagmo::simulated_annealing(start, start / 100.0, temperatures, 1, bin, 1.0, seed));
    }
    case Optimiser::de:
      return pagmo::algorithm(pagmo::de(generations, 0.8, 0.9, 2, tolerance, tolerance, seed));
    case Optimiser::sade:
      return pagmo::algorithm(pagmo::sade(generations, 2, 1, tolerance, tolerance, false, seed));
    case Optimiser::pso: {
      pagmo::pso_gen pso(generations, 0.7298, 2.05, 2.05, 0.5, 5, 2, 4, false, seed);
      pso.set_bfe(pagmo::bfe(SearchBatch{&search}));
      return pagmo::algorithm(pso);
    }
    default:
      throw std::logic_error(to_string(search.options().optimiser) + " is not a pagmo optimiser");
  }
}

}  // namespace

void minimise_with_pagmo(FalsificationSearch& search) {
  const FalsificationOptions& options = search.options();
  if (options.population < 7)
    throw std::invalid_argument(
        "the pagmo2 optimisers need a population of at least 7 (sade's "
        "minimum), got " +
        std::to_string(options.population));
  const auto seed = static_cast<unsigned>(mix_seed(options.seed));
  try {
    const pagmo::problem problem{RobustnessProblem{&search}};
    pagmo::population population(problem, SearchBatch{&search}, options.population, seed);
    const pagmo::algorithm algorithm = make_algorithm(search, population, seed);
    for (uint64_t before = 0; before < search.summary().evaluations && !search.done();) {
      before = search.summary().evaluations;
      population = algorithm.evolve(population);
    }
  } catch (const SearchDone&) {
  }
}

}  // namespace handover
