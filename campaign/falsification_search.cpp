#include "campaign/falsification_search.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace handover {

FalsificationSearch::FalsificationSearch(const std::vector<FalsificationBound>& box,
                                         BatchRobustness robustness,
                                         const FalsificationOptions& options)
    : box_(box), robustness_(std::move(robustness)), options_(options) {
  if (box_.empty())
    throw std::invalid_argument("falsification needs at least one parameter to vary");
  for (const FalsificationBound& b : box_)
    if (!(b.lower < b.upper))
      throw std::invalid_argument("falsification bound of " + b.name + " is empty or reversed");
}

std::vector<double> FalsificationSearch::evaluate(const std::vector<std::vector<double>>& points) {
  std::vector<std::vector<double>> allowed = points;
  if (allowed.size() > remaining()) allowed.resize(remaining());
  if (allowed.empty()) return {};
  const std::vector<double> values = robustness_(allowed);
  if (values.size() != allowed.size())
    throw std::logic_error("a batch robustness returned " + std::to_string(values.size()) +
                           " values for " + std::to_string(allowed.size()) + " points");
  for (size_t i = 0; i < allowed.size(); ++i) {
    if (std::isnan(values[i]))
      throw std::invalid_argument("the robustness is NaN at evaluation " +
                                  std::to_string(summary_.evaluations + 1));
    ++summary_.evaluations;
    if (summary_.best.empty() || values[i] < summary_.robustness) {
      summary_.best = allowed[i];
      summary_.robustness = values[i];
    }
    if (values[i] < 0.0 && !summary_.first_failure) summary_.first_failure = summary_.evaluations;
  }
  return values;
}

bool FalsificationSearch::done() const {
  return remaining() == 0 || (options_.stop_at_failure && summary_.falsified());
}

uint64_t FalsificationSearch::remaining() const {
  return summary_.evaluations >= options_.max_evaluations
             ? 0
             : options_.max_evaluations - summary_.evaluations;
}

}  // namespace handover
