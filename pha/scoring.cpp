#include "pha/scoring.hpp"

#include <stdexcept>

namespace handover {

EstimateScore score_estimates(const std::vector<EstimateRow>& rows, const std::vector<int>& truth,
                              int mode_count) {
  EstimateScore score;
  score.confusion = Eigen::MatrixXi::Zero(mode_count, mode_count);
  for (size_t k = 0; k < rows.size(); ++k) {
    if (truth[k] < 0) continue;
    ++score.scored_steps;
    ++score.confusion(truth[k], rows[k].map_mode);
    if (rows[k].map_mode != truth[k]) ++score.map_errors;
    if (k > 0 && truth[k - 1] >= 0 && truth[k] != truth[k - 1])
      score.delays.push_back({rows[k].time_s, truth[k - 1], truth[k], std::nullopt});
  }
  if (score.scored_steps == 0)
    throw std::invalid_argument("the trace has no true mode to score against");
  score.map_error_percent = 100.0 * score.map_errors / score.scored_steps;
  for (size_t d = 0; d < score.delays.size(); ++d) {
    TransitionDelay& delay = score.delays[d];
    const double until = d + 1 < score.delays.size() ? score.delays[d + 1].time_s : 1e300;
    for (const EstimateRow& row : rows)
      if (row.time_s >= delay.time_s && row.time_s < until && row.map_mode == delay.to) {
        delay.delay_s = row.time_s - delay.time_s;
        break;
      }
  }
  return score;
}

nlohmann::json to_json(const EstimateScore& score, const std::vector<std::string>& modes) {
  nlohmann::json json;
  json["scored_steps"] = score.scored_steps;
  json["map_errors"] = score.map_errors;
  json["map_error_percent"] = score.map_error_percent;
  nlohmann::json confusion;
  for (int t = 0; t < score.confusion.rows(); ++t)
    for (int m = 0; m < score.confusion.cols(); ++m)
      confusion[modes[t]][modes[m]] = score.confusion(t, m);
  json["confusion_true_by_map"] = confusion;
  json["transitions"] = nlohmann::json::array();
  for (const TransitionDelay& d : score.delays)
    json["transitions"].push_back(
        {{"time_s", d.time_s},
         {"from", modes[d.from]},
         {"to", modes[d.to]},
         {"detection_delay_s", d.delay_s ? nlohmann::json(*d.delay_s) : nlohmann::json(nullptr)}});
  return json;
}

}  // namespace handover
