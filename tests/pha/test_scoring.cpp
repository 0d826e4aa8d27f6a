#include <gtest/gtest.h>

#include "pha/scoring.hpp"

namespace handover {
namespace {

std::vector<EstimateRow> rows_with_map(const std::vector<int>& map) {
  std::vector<EstimateRow> rows;
  for (size_t k = 0; k < map.size(); ++k) rows.push_back({0.1 * k, map[k], {}, {}, 1.0});
  return rows;
}

TEST(Scoring, CountsErrorsConfusionAndDelays) {
  const std::vector<int> truth = {0, 0, 2, 2, 2, 1, 1, 1, 0, 0};
  const std::vector<int> map = {0, 0, 0, 2, 2, 2, 2, 1, 0, 0};
  const EstimateScore score = score_estimates(rows_with_map(map), truth, 3);
  EXPECT_EQ(score.scored_steps, 10);
  EXPECT_EQ(score.map_errors, 3);
  EXPECT_DOUBLE_EQ(score.map_error_percent, 30.0);
  EXPECT_EQ(score.confusion(2, 0), 1);
  EXPECT_EQ(score.confusion(1, 2), 2);
  ASSERT_EQ(score.delays.size(), 3u);
  EXPECT_NEAR(*score.delays[0].delay_s, 0.1, 1e-12);
  EXPECT_NEAR(*score.delays[1].delay_s, 0.2, 1e-12);
  EXPECT_NEAR(*score.delays[2].delay_s, 0.0, 1e-12);
}

TEST(Scoring, UndetectedTransitionHasNoDelayAndUnknownModesAreSkipped) {
  const std::vector<int> truth = {0, 1, 1, 0, -1};
  const EstimateScore score = score_estimates(rows_with_map({0, 0, 0, 0, 2}), truth, 3);
  EXPECT_EQ(score.scored_steps, 4);
  EXPECT_FALSE(score.delays[0].delay_s.has_value());
  EXPECT_THROW(score_estimates(rows_with_map({0}), {-1}, 3), std::invalid_argument);
}

}  // namespace
}  // namespace handover
