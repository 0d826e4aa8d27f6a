#pragma once
// The bookkeeping every optimiser of campaign/falsification.hpp shares: the budget, the lowest
// robustness so far and where, and the first failure, kept in the order the search asked for
// its points (so a batch evaluated in parallel leaves the same record as one evaluated in turn).
#include <vector>

#include "campaign/falsification.hpp"

namespace handover {

class FalsificationSearch {
 public:
  // Throws std::invalid_argument for an empty box or an empty or reversed bound.
  FalsificationSearch(const std::vector<FalsificationBound>& box, BatchRobustness robustness,
                      const FalsificationOptions& options);

  // The robustness of the first points the budget still allows (all of them when it allows
  // that many), recorded in order; throws std::invalid_argument for a NaN.
  std::vector<double> evaluate(const std::vector<std::vector<double>>& points);
  // The budget is spent, or a failure found when the options stop at the first.
  bool done() const;
  uint64_t remaining() const;

  const std::vector<FalsificationBound>& box() const { return box_; }
  const FalsificationOptions& options() const { return options_; }
  const FalsificationSummary& summary() const { return summary_; }

 private:
  std::vector<FalsificationBound> box_;
  BatchRobustness robustness_;
  FalsificationOptions options_;
  FalsificationSummary summary_;
};

}  // namespace handover
