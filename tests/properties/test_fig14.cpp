#include <gtest/gtest.h>

#include <iostream>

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

}  // namespace
}  // namespace handover
