#pragma once
// Does a recording behave as the model says? A Kalman filter in a given mode sequence (the
// trace's true mode, or an estimator's MAP mode) predicts each observation one step ahead; if
// the model is right, the normalised innovation squared (NIS) eᵀ S⁻¹ e of each step is χ²(p),
// so N times the mean NIS over N steps is χ²(N·p) (Bar-Shalom, Li & Kirubarajan, Sec. 5.4).
#include <string>
#include <vector>

#include "pha/discretisation.hpp"
#include "pha/trace_estimation.hpp"

namespace handover {

struct ConsistencyOptions {
  double confidence = 0.95;  // two-sided probability of the interval for the mean NIS
};

struct InnovationConsistency {
  int steps = 0;             // N: steps after the first observation
  int observation_size = 0;  // p
  double mean_nis = 0.0;
  double lower_bound = 0.0;  // χ²(N·p) quantile at (1 − confidence)/2, divided by N
  double upper_bound = 0.0;  // likewise at (1 + confidence)/2
  bool consistent = false;   // mean NIS within the bounds
  double confidence = 0.95;
  std::vector<double> nis;  // per step

  std::string BriefReport() const;
};

// Filters `inputs` with the model in `modes[k]` (model mode index per sample; the mode of the
// step that ends at sample k is modes[k]), inputs held at the mean of each step's two samples as
// the estimators do. Throws std::invalid_argument for a mode index out of range.
InnovationConsistency innovation_consistency(const DiscreteModel& model,
                                             const EstimatorInputs& inputs,
                                             const std::vector<int>& modes,
                                             const ConsistencyOptions& options = {});

}  // namespace handover
