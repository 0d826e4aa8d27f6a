#include "campaign/falsification.hpp"

#include <algorithm>
#include <stdexcept>

#include "campaign/falsification_search.hpp"
#include "campaign/pagmo_falsification.hpp"
#include "core/random.hpp"

namespace handover {
namespace {

// Seeded uniform draws over the box (stream (seed, 0, falsification)), `count` in all, asked
// for in batches of `batch`.
void sample_uniformly(FalsificationSearch& search, uint64_t count, uint64_t batch) {
  RandomStream stream(search.options().seed, 0, RandomPurpose::falsification);
  for (uint64_t drawn = 0; drawn < count && !search.done();) {
    std::vector<std::vector<double>> points;
    for (; points.size() < std::max<uint64_t>(batch, 1) && drawn < count; ++drawn) {
      std::vector<double> x;
      for (const FalsificationBound& b : search.box())
        x.push_back(stream.uniform(b.lower, b.upper));
      points.push_back(std::move(x));
    }
    search.evaluate(points);
  }
}

// Compass search: try ± step along each parameter, move to any improvement, else halve.
void compass_search(FalsificationSearch& search) {
  const std::vector<FalsificationBound>& box = search.box();
  double step = search.options().initial_step;
  while (step >= search.options().tolerance && !search.done()) {
    bool improved = false;
    for (size_t i = 0; i < box.size() && !search.done(); ++i)
      for (double sign : {-1.0, 1.0}) {
        if (search.done()) break;
        std::vector<double> x = search.summary().best;
        const double width = box[i].upper - box[i].lower;
        x[i] = std::clamp(x[i] + sign * step * width, box[i].lower, box[i].upper);
        if (x[i] == search.summary().best[i]) continue;
        const double before = search.summary().robustness;
        search.evaluate({x});
        if (search.summary().robustness < before) {
          improved = true;
          break;
        }
      }
    if (!improved) step *= 0.5;
  }
}

}  // namespace

const std::vector<Optimiser>& all_optimisers() {
  static const std::vector<Optimiser> all = {Optimiser::uniform,
                                             Optimiser::compass,
                                             Optimiser::cmaes,
                                             Optimiser::xnes,
                                             Optimiser::simulated_annealing,
                                             Optimiser::de,
                                             Optimiser::sade,
                                             Optimiser::pso};
  return all;
}

std::string to_string(Optimiser optimiser) {
  switch (optimiser) {
    case Optimiser::uniform:
      return "uniform";
    case Optimiser::compass:
      return "compass";
    case Optimiser::cmaes:
      return "cmaes";
    case Optimiser::xnes:
      return "xnes";
    case Optimiser::simulated_annealing:
      return "simulated_annealing";
    case Optimiser::de:
      return "de";
    case Optimiser::sade:
      return "sade";
    case Optimiser::pso:
      return "pso";
  }
  throw std::logic_error("unknown optimiser");
}

Optimiser parse_optimiser(const std::string& name) {
  std::string known;
  for (Optimiser optimiser : all_optimisers()) {
    if (to_string(optimiser) == name) return optimiser;
    known += (known.empty() ? "" : ", ") + to_string(optimiser);
  }
  throw std::invalid_argument("unknown optimiser '" + name + "'; expected one of " + known);
}

FalsificationSummary minimise_batch_robustness(const std::vector<FalsificationBound>& box,
                                               const BatchRobustness& robustness,
                                               const FalsificationOptions& options) {
  FalsificationSearch search(box, robustness, options);
  switch (options.optimiser) {
    case Optimiser::uniform:
      sample_uniformly(search, options.max_evaluations, options.population);
      break;
    case Optimiser::compass:
      sample_uniformly(search, std::max<uint64_t>(options.samples, 1), options.population);
      compass_search(search);
      break;
    default:
      minimise_with_pagmo(search);
  }
  return search.summary();
}

FalsificationSummary minimise_robustness(const std::vector<FalsificationBound>& box,
                                         const Robustness& robustness,
                                         const FalsificationOptions& options) {
  return minimise_batch_robustness(
      box,
      [&](const std::vector<std::vector<double>>& points) {
        std::vector<double> values;
        for (const std::vector<double>& x : points) values.push_back(robustness(x));
        return values;
      },
      options);
}

}  // namespace handover
