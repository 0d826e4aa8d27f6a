#pragma once
// Scoring an estimate against the true modes the way Fig. 14 does: the percentage of steps at
// which the MAP mode differs from the true mode, with the confusion matrix and the delay from
// each true transition to its detection.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pha/trace_estimation.hpp"

namespace handover {

struct TransitionDelay {
  double time_s = 0.0;  // when the true mode changed
  int from = 0, to = 0;
  std::optional<double> delay_s;  // until the MAP mode first equals `to`; none if never before
                                  // the next true transition
};

struct EstimateScore {
  int scored_steps = 0;  // steps with a known true mode
  int map_errors = 0;
  double map_error_percent = 0.0;
  Eigen::MatrixXi confusion;  // [true][map]
  std::vector<TransitionDelay> delays;
};

// Throws std::invalid_argument if no step has a true mode.
EstimateScore score_estimates(const std::vector<EstimateRow>& rows,
                              const std::vector<int>& true_modes, int mode_count);

nlohmann::json to_json(const EstimateScore& score, const std::vector<std::string>& modes);

}  // namespace handover
