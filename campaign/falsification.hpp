#pragma once
// Falsification in the manner of S-TaLiRo: search the box of a campaign's parameters for the
// values that bring a property's robustness lowest, a negative one being a failure found.
// Seeded uniform sampling of the box, then a coordinate (compass) search from the best sample.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace handover {

struct FalsificationBound {
  std::string name;
  double lower = 0.0;
  double upper = 0.0;
};

struct FalsificationOptions {
  uint64_t seed = 1;
  uint64_t samples = 20;           // uniform draws over the box before the local search
  uint64_t max_evaluations = 100;  // calls to the objective in all
  double initial_step = 0.25;      // compass step, as a share of each parameter's range
  double tolerance = 1e-3;         // stop when the step falls below this share of the range
  bool stop_at_failure = false;    // stop at the first negative robustness
};

struct FalsificationSummary {
  std::vector<double> best;  // the parameters (in the bounds' order) of the lowest robustness
  double robustness = 0.0;   // there
  uint64_t evaluations = 0;
  bool falsified() const { return robustness < 0.0; }
};

// Minimises `robustness` over the box; throws std::invalid_argument for an empty or reversed
// bound. The same seed gives the same search.
FalsificationSummary minimise_robustness(
    const std::vector<FalsificationBound>& box,
    const std::function<double(const std::vector<double>&)>& robustness,
    const FalsificationOptions& options = {});

}  // namespace handover
