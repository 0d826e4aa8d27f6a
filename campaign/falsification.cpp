#include "campaign/falsification.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/random.hpp"

namespace handover {

FalsificationSummary minimise_robustness(
    const std::vector<FalsificationBound>& box,
    const std::function<double(const std::vector<double>&)>& robustness,
    const FalsificationOptions& options) {
  if (box.empty())
    throw std::invalid_argument("falsification needs at least one parameter to vary");
  for (const FalsificationBound& b : box)
    if (!(b.lower < b.upper))
      throw std::invalid_argument("falsification bound of " + b.name + " is empty or reversed");
  FalsificationSummary summary;
  auto evaluate = [&](const std::vector<double>& x) {
    const double value = robustness(x);
    ++summary.evaluations;
    if (summary.best.empty() || value < summary.robustness) {
      summary.best = x;
      summary.robustness = value;
    }
  };
  auto done = [&] {
    return summary.evaluations >= options.max_evaluations ||
           (options.stop_at_failure && summary.falsified());
  };
  RandomStream stream(options.seed, 0, RandomPurpose::falsification);
  for (uint64_t i = 0; i < std::max<uint64_t>(options.samples, 1) && !done(); ++i) {
    std::vector<double> x;
    for (const FalsificationBound& b : box) x.push_back(stream.uniform(b.lower, b.upper));
    evaluate(x);
  }
  // Compass search: try ± step along each parameter, move to any improvement, else halve.
  double step = options.initial_step;
  while (step >= options.tolerance && !done()) {
    bool improved = false;
    for (size_t i = 0; i < box.size() && !done(); ++i)
      for (double sign : {-1.0, 1.0}) {
        if (done()) break;
        std::vector<double> x = summary.best;
        const double width = box[i].upper - box[i].lower;
        x[i] = std::clamp(x[i] + sign * step * width, box[i].lower, box[i].upper);
        if (x[i] == summary.best[i]) continue;
        const double before = summary.robustness;
        evaluate(x);
        if (summary.robustness < before) {
          improved = true;
          break;
        }
      }
    if (!improved) step *= 0.5;
  }
  return summary;
}

}  // namespace handover
