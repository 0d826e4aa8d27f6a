#include <gtest/gtest.h>

#include <iostream>

#include "core/csv.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "properties/fig14_campaign.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

class Fig14 : public ::testing::Test {
 protected:
  Fig14Summary run(const Fig14Options& options, const std::string& name) const {
    const Fig14Campaign campaign(plant, 0.1, tasks, kConfigDir + "/pha_model.yaml", options);
    CampaignOptions runner = campaign.runner_options(temp.file(name), "test", options.threads);
    runner.show_progress = false;
    return campaign.run(runner).front();
  }
  const Fig14Cell& cell(const Fig14Summary& s, const std::string& scenario, double mass) const {
    for (const Fig14Cell& c : s.cells)
      if (c.scenario == scenario && c.mass_kg == mass) return c;
    throw std::logic_error("no such cell");
  }
  TaskConfig tasks = TaskConfig::load(kConfigDir + "/task.yaml");
  EndpointPlant plant{EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml")};
  testing::TempDir temp;
};

// The paper's findings on seeded endpoint-plant trials (300 per cell, seed 2026), in every
// scenario: the heavy object is tracked almost perfectly, and the error grows as the mass
// falls, each lighter cell's interval wholly above the next heavier one's.
TEST_F(Fig14, HeavyObjectIsTrackedAlmostPerfectlyAndErrorsGrowAsMassFalls) {
  Fig14Options options;
  options.trials = 300;  // at 100, missed at 1.175 and 2.05 kg differ by 0.01 points
  options.seed = 2026;
  const Fig14Summary summary = run(options, "out");
  std::cout << summary.table();
  for (const std::string& scenario : options.scenarios) {
    const Fig14Cell &light = cell(summary, scenario, 0.55),
                    &middle = cell(summary, scenario, 1.175),
                    &heavy = cell(summary, scenario, 2.05);
    EXPECT_LE(heavy.mean_error_percent, 2.0) << scenario;
    EXPECT_GT(light.interval_low, middle.interval_high) << scenario;
    EXPECT_GT(middle.interval_low, heavy.interval_high) << scenario;
  }
}

TEST_F(Fig14, SameNumbersForAnyThreadCount) {
  Fig14Options options;
  options.scenarios = {"stuck", "slipped"};
  options.masses_kg = {1.175};
  options.trials = 6;
  options.threads = 1;
  const Fig14Summary one = run(options, "one");
  options.threads = 2;
  const Fig14Summary two = run(options, "two");
  EXPECT_EQ(one.to_json(options).dump(), two.to_json(options).dump());
}

TEST_F(Fig14, CellResultsDoNotDependOnOtherCells) {
  Fig14Options options;
  options.scenarios = {"transfer"};
  options.masses_kg = {0.55};
  options.trials = 4;
  const Fig14Summary alone = run(options, "alone");
  options.scenarios = {"missed", "transfer"};
  const Fig14Summary together = run(options, "together");
  EXPECT_EQ(cell(alone, "transfer", 0.55).error_percent,
            cell(together, "transfer", 0.55).error_percent);
}

// A requirement on the MAP error is judged in each cell it covers, on the interval the table
// shows for it: met at or above its upper bound, violated below its lower one.
TEST_F(Fig14, RequirementsAreJudgedOnEachCellsInterval) {
  Fig14Options options;
  options.scenarios = {"transfer", "stuck"};
  options.masses_kg = {0.55, 2.05};
  options.trials = 6;
  const Fig14Summary summary = run(options, "out");
  const Fig14Cell& stuck_light = cell(summary, "stuck", 0.55);
  // Between the mean and the upper bound (at the mean no number of trials would decide it).
  const double between = 0.5 * (stuck_light.mean_error_percent + stuck_light.interval_high);
  ASSERT_LT(stuck_light.mean_error_percent, between);
  const Requirement::Bound at_most = Requirement::Bound::at_most;
  const std::vector<RequirementResult> results = judge_fig14_requirements(
      {{"map_error_percent", 100.0, at_most}, {"stuck.map_error_percent", between, at_most}},
      summary, options.confidence);
  ASSERT_EQ(results.size(), 6u);  // every cell, then stuck's two
  EXPECT_EQ(results[0].name(), "map_error_percent[transfer, 0.55 kg] <= 100");
  EXPECT_EQ(results[3].name(), "map_error_percent[stuck, 2.05 kg] <= 100");
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(results[i].verdict, RequirementVerdict::met) << results[i].name();
    EXPECT_EQ(results[i].estimate, summary.cells[i].mean_error_percent);
    EXPECT_EQ(results[i].interval.lower, summary.cells[i].interval_low);
    EXPECT_EQ(results[i].interval.upper, summary.cells[i].interval_high);
  }
  EXPECT_EQ(results[4].name(), "map_error_percent[stuck, 0.55 kg] <= " + format_number(between));
  EXPECT_EQ(results[4].verdict, RequirementVerdict::undecided);
  EXPECT_GT(results[4].trials_to_decide.value_or(0), 0u);
  const Fig14Cell& stuck_heavy = cell(summary, "stuck", 2.05);
  EXPECT_EQ(results[5].verdict, stuck_heavy.interval_high <= between ? RequirementVerdict::met
                                : stuck_heavy.interval_low > between
                                    ? RequirementVerdict::violated
                                    : RequirementVerdict::undecided);
}

// Bad requirements name the file, the line and the field.
TEST(Fig14Requirements, AreRefusedAtTheirLine) {
  const std::vector<std::string> scenarios = {"transfer", "stuck"};
  auto refusal = [&](const std::string& entry) {
    const ConfigMap root =
        ConfigMap::load_text("name: f\nrequirements:\n  " + entry + "\n", "f14.yaml");
    try {
      read_fig14_requirements(root, scenarios);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal("map_error_percent: {at_most: 5}"), "accepted");
  EXPECT_EQ(refusal("stuck.map_error_percent: {at_most: 5}"), "accepted");
  EXPECT_EQ(refusal("map_error: {at_most: 5}"),
            "f14.yaml:3: field 'requirements.map_error': unknown requirement 'map_error'; "
            "expected map_error_percent (in every cell) or <scenario>.map_error_percent (in each "
            "cell of one scenario)");
  EXPECT_EQ(refusal("slipped.map_error_percent: {at_most: 5}"),
            "f14.yaml:3: field 'requirements.slipped.map_error_percent': unknown scenario "
            "'slipped'; the campaign runs transfer, stuck");
  EXPECT_NE(refusal("map_error_percent: {at_most: 150}")
                .find("f14.yaml:3: field 'requirements.map_error_percent.at_most': value 150 "
                      "outside the allowed range [0, 100]"),
            std::string::npos);
  EXPECT_NE(refusal("map_error_percent: {at_most: 5, trials: 3}")
                .find("f14.yaml:3: field 'requirements.map_error_percent.trials': unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace handover
