// Fig. 14 as a campaign: the table computed from the trial log equals the direct computation
// (the per-cell seeding and the statistics of the loop the campaign replaced), and a killed
// and resumed campaign gives the same fig14.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "campaign/statistics.hpp"
#include "core/random.hpp"
#include "pha/scoring.hpp"
#include "pha/trace_estimation.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "properties/fig14_campaign.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;
const std::string kModel = kConfigDir + "/pha_model.yaml";

class Fig14CampaignTest : public ::testing::Test {
 protected:
  Fig14CampaignTest() {
    options.scenarios = {"transfer", "stuck"};
    options.masses_kg = {0.55, 2.05};
    options.trials = 3;
    options.seed = 7;
  }
  std::vector<Fig14Summary> run(const Fig14Campaign& campaign, const std::string& directory,
                                int threads = 2) const {
    CampaignOptions runner = campaign.runner_options(directory, "test", threads);
    runner.show_progress = false;
    return campaign.run(runner);
  }
  TaskConfig tasks = TaskConfig::load(kConfigDir + "/task.yaml");
  EndpointPlant plant{EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml")};
  Fig14Options options;
  testing::TempDir temp;
};

// The loop the campaign replaced, written out: trial t of cell (scenario, mass) on streams
// (mix_seed(seed ^ FNV-1a("scenario/mass")), t), scored on its own, reduced in trial order.
Fig14Summary direct_computation(const Plant& plant, const TaskConfig& tasks,
                                const Fig14Options& options) {
  Fig14Summary summary;
  for (const std::string& scenario : options.scenarios)
    for (double mass : options.masses_kg) {
      std::ostringstream text;
      text << scenario << '/' << std::setprecision(17) << mass;
      uint64_t key = 1469598103934665603ULL;
      for (char c : text.str()) key = (key ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
      const PhaModel model = PhaModel::load(kModel, mass);
      const DiscreteModel discrete = discretise(model);
      Fig14Cell cell;
      cell.scenario = scenario;
      cell.mass_kg = mass;
      for (int t = 0; t < options.trials; ++t) {
        const Trace trace = simulate(plant, tasks.task(scenario),
                                     {mass, mix_seed(options.seed ^ key), uint64_t(t)}, 0.1);
        const EstimatorInputs inputs = bind_trace(model, trace, "trace");
        auto estimator = make_estimator("kbest", discrete, options.estimator_options);
        const EstimateScore score = score_estimates(estimate_trace(*estimator, inputs),
                                                    inputs.true_modes, model.mode_count());
        double delay = 0.0;
        int detected = 0;
        for (const TransitionDelay& d : score.delays)
          if (d.delay_s)
            delay += *d.delay_s, ++detected;
          else
            ++cell.undetected_transitions;
        cell.error_percent.push_back(score.map_error_percent);
        cell.mean_detection_delay_s.push_back(detected > 0 ? delay / detected : 0.0);
      }
      const MeanInterval interval = mean_confidence_interval(cell.error_percent, 0.95);
      cell.mean_error_percent = interval.mean;
      cell.interval_low = std::max(0.0, interval.lower);
      cell.interval_high = interval.upper;
      summary.cells.push_back(cell);
    }
  return summary;
}

TEST_F(Fig14CampaignTest, TableFromRecordsEqualsTheDirectComputation) {
  const Fig14Campaign campaign(plant, 0.1, tasks, kModel, options);
  EXPECT_EQ(campaign.trials(), 12u);
  const Fig14Summary from_records = run(campaign, temp.file("out")).front();
  const Fig14Summary direct = direct_computation(plant, tasks, options);
  EXPECT_EQ(from_records.table(), direct.table());
  EXPECT_EQ(from_records.to_json(options).dump(), direct.to_json(options).dump());
  ASSERT_EQ(from_records.cells.size(), 4u);
  for (size_t c = 0; c < direct.cells.size(); ++c) {
    EXPECT_EQ(from_records.cells[c].error_percent, direct.cells[c].error_percent);
    EXPECT_EQ(from_records.cells[c].mean_detection_delay_s, direct.cells[c].mean_detection_delay_s);
  }
}

TEST_F(Fig14CampaignTest, KilledAndResumedCampaignGivesTheSameFig14Json) {
  const Fig14Campaign campaign(plant, 0.1, tasks, kModel, options);
  const std::string whole = run(campaign, temp.file("whole"))[0].to_json(options).dump();

  // A run killed after 5 trials, in the middle of writing the sixth line.
  const std::string killed = temp.file("killed");
  run(campaign, killed, 1);
  const std::string log = killed + "/trials.jsonl";
  std::ifstream in(log);
  std::string line, kept;
  for (int i = 0; i < 5 && std::getline(in, line); ++i) kept += line + "\n";
  std::getline(in, line);
  in.close();
  kept += line.substr(0, line.size() / 2);
  std::ofstream(log, std::ios::trunc) << kept;
  std::filesystem::remove(killed + "/summary.json");

  CampaignOptions runner = campaign.runner_options(killed, "test", 2);
  runner.show_progress = false;
  const CampaignSummary summary =
      run_campaign(runner, [&](uint64_t trial) { return campaign(trial); });
  EXPECT_EQ(summary.timing.resumed_trials, 5u);
  EXPECT_EQ(summary.timing.trials_run, 7u);
  EXPECT_EQ(campaign.report(killed, summary)[0].to_json(options).dump(), whole);
}

TEST_F(Fig14CampaignTest, TrialsRecordTheirCellAndWhatTheTableNeeds) {
  const Fig14Campaign campaign(plant, 0.1, tasks, kModel, options);
  const TrialOutcome outcome = campaign(7);  // cell 2 (stuck, 0.55 kg), its trial 1
  EXPECT_EQ(outcome.details["scenario"], "stuck");
  EXPECT_EQ(outcome.details["mass_kg"], 0.55);
  EXPECT_EQ(outcome.details["cell"], 2);
  EXPECT_EQ(outcome.details["cell_trial"], 1);
  for (const char* key : {"map_error_percent", "mean_detection_delay_s", "undetected_transitions"})
    EXPECT_TRUE(outcome.details.contains(key)) << key;
  EXPECT_EQ(outcome.verdicts.count("estimator.detects_every_transition"), 1u);
}

TEST_F(Fig14CampaignTest, AnIncompleteLogIsRefused) {
  const Fig14Campaign campaign(plant, 0.1, tasks, kModel, options);
  std::vector<TrialRecord> records;
  for (uint64_t i = 0; i < campaign.trials(); ++i)
    if (i != 4) records.push_back({i, campaign(i), 0.0});
  EXPECT_THROW(fig14_from_records(records, options), std::invalid_argument);
}

TEST_F(Fig14CampaignTest, ComparisonVariantsShareTheTrialsOfTheCampaign) {
  options.scenarios = {"stuck"};
  options.masses_kg = {1.175};
  options.trials = 2;
  std::vector<EstimatorVariant> variants = {{"kbest k=20", "kbest", options.estimator_options},
                                            {"imm", "imm", options.estimator_options}};
  const Fig14Campaign comparison(plant, 0.1, tasks, kModel, options, variants);
  const std::vector<Fig14Summary> summaries = run(comparison, temp.file("comparison"));
  ASSERT_EQ(summaries.size(), 2u);
  const Fig14Campaign alone(plant, 0.1, tasks, kModel, options);
  EXPECT_EQ(summaries[0].cells[0].error_percent,
            run(alone, temp.file("alone"))[0].cells[0].error_percent);
  EXPECT_GT(summaries[1].cells[0].estimator_steps, 0);
}

}  // namespace
}  // namespace handover
