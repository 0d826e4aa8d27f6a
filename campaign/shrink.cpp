#include "campaign/shrink.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover {
namespace {

// Counts calls and stops them at the budget; past it every candidate counts as passing, so no
// move is kept that was not checked.
class BudgetedPredicate {
 public:
  BudgetedPredicate(const std::function<bool(const std::vector<double>&)>& fails, uint64_t budget)
      : fails_(fails), budget_(budget) {}

  bool operator()(const std::vector<double>& values) {
    if (evaluations_ >= budget_) return false;
    ++evaluations_;
    return fails_(values);
  }
  uint64_t evaluations() const { return evaluations_; }
  bool exhausted() const { return evaluations_ >= budget_; }

 private:
  const std::function<bool(const std::vector<double>&)>& fails_;
  uint64_t budget_;
  uint64_t evaluations_ = 0;
};

// Moves values[i] as close to `target` as still fails; returns how far it moved.
double shrink_one(std::vector<double>& values, size_t i, double target, double tolerance,
                  BudgetedPredicate& fails) {
  const double start = values[i];
  if (std::abs(start - target) <= tolerance) return 0.0;
  values[i] = target;
  if (fails(values)) return std::abs(start - target);
  // Invariant: `passing` passes, `failing` fails, the two close in on the boundary.
  double passing = target;
  double failing = start;
  while (std::abs(failing - passing) > tolerance && !fails.exhausted()) {
    values[i] = 0.5 * (passing + failing);
    (fails(values) ? failing : passing) = values[i];
  }
  values[i] = failing;
  return std::abs(start - failing);
}

}  // namespace

ShrinkSummary shrink_failure(const std::vector<ShrinkParameter>& failing,
                             const std::function<bool(const std::vector<double>&)>& fails,
                             const ShrinkOptions& options) {
  if (!(options.tolerance > 0.0)) throw std::invalid_argument("tolerance must be positive");
  std::vector<double> values;
  std::vector<double> targets;
  for (const ShrinkParameter& parameter : failing) {
    if (!(parameter.lower <= parameter.upper) || parameter.value < parameter.lower ||
        parameter.value > parameter.upper) {
      throw std::invalid_argument("parameter '" + parameter.name + "' lies outside its bounds");
    }
    values.push_back(parameter.value);
    targets.push_back(std::clamp(parameter.nominal, parameter.lower, parameter.upper));
  }
  BudgetedPredicate budgeted(fails, options.max_evaluations);
  if (!budgeted(values)) throw std::invalid_argument("the starting parameters do not fail");

  // A later parameter's move can let an earlier one shrink further, hence the repeated passes.
  bool moved = true;
  while (moved && !budgeted.exhausted()) {
    moved = false;
    for (size_t i = 0; i < values.size(); ++i) {
      if (shrink_one(values, i, targets[i], options.tolerance, budgeted) > options.tolerance) {
        moved = true;
      }
    }
  }

  ShrinkSummary summary;
  summary.parameters = failing;
  for (size_t i = 0; i < values.size(); ++i) summary.parameters[i].value = values[i];
  summary.evaluations = budgeted.evaluations();
  summary.budget_exhausted = budgeted.exhausted();
  return summary;
}

}  // namespace handover
