#include <gtest/gtest.h>

#include "properties/coverage.hpp"
#include "properties/handover_campaign.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// A 6 s trace at 0.1 s: each sample's true mode and command, and the estimate's MAP mode.
struct Script {
  std::vector<GraspMode> truth;
  std::vector<std::optional<HandCommand>> commands;
  std::vector<GraspMode> map;
};

Script quiet_script(GraspMode mode = GraspMode::empty) {
  return {std::vector<GraspMode>(60, mode), std::vector<std::optional<HandCommand>>(60),
          std::vector<GraspMode>(60, mode)};
}

void set(std::vector<GraspMode>& modes, size_t from, GraspMode mode) {
  for (size_t k = from; k < modes.size(); ++k) modes[k] = mode;
}

void command(Script& script, size_t begin, size_t end, HandCommand command) {
  for (size_t k = begin; k < end; ++k) script.commands[k] = command;
}

std::vector<CommandOutcome> outcomes_of(const Script& script) {
  Trace trace;
  std::vector<EstimateRow> rows;
  for (size_t k = 0; k < script.truth.size(); ++k) {
    TraceSample sample;
    sample.time_s = 0.1 * static_cast<double>(k);
    sample.mode = script.truth[k];
    sample.command = script.commands[k];
    trace.samples.push_back(sample);
    EstimateRow row;
    row.time_s = sample.time_s;
    row.map_mode = static_cast<int>(script.map[k]);
    rows.push_back(row);
  }
  return command_outcomes(trace, rows);
}

TEST(CommandOutcomes, NamesEachCommandsTrueOutcomeAndWhenTheMapModeCaughtIt) {
  Script script = quiet_script();
  command(script, 15, 25, HandCommand::WAM2_CLOSE);
  set(script.truth, 18, GraspMode::both);
  set(script.map, 20, GraspMode::both);  // caught 0.2 s after the true change
  command(script, 30, 40, HandCommand::WAM1_OPEN);
  set(script.truth, 33, GraspMode::WAM2);
  set(script.map, 36, GraspMode::WAM2);     // 0.3 s
  set(script.truth, 50, GraspMode::empty);  // a drop outside every window, never caught

  const std::vector<CommandOutcome> outcomes = outcomes_of(script);
  ASSERT_EQ(outcomes.size(), 3u);
  EXPECT_EQ(outcomes[0].command, "WAM2-CLOSE");
  EXPECT_EQ(outcomes[0].from, "empty");
  EXPECT_EQ(outcomes[0].to, "both");
  EXPECT_DOUBLE_EQ(outcomes[0].start_s, 1.8);  // the true change, inside the window
  ASSERT_TRUE(outcomes[0].caught_after_s);
  EXPECT_NEAR(*outcomes[0].caught_after_s, 0.2, 1e-12);
  EXPECT_EQ(outcomes[1].command, "WAM1-OPEN");
  EXPECT_EQ(outcomes[1].from, "both");
  EXPECT_EQ(outcomes[1].to, "WAM2");
  EXPECT_NEAR(*outcomes[1].caught_after_s, 0.3, 1e-12);
  EXPECT_EQ(outcomes[2].command, "");  // no command: a change of the physics' own
  EXPECT_EQ(outcomes[2].from, "WAM2");
  EXPECT_EQ(outcomes[2].to, "empty");
  EXPECT_DOUBLE_EQ(outcomes[2].start_s, 5.0);
  EXPECT_FALSE(outcomes[2].caught_after_s);
}

TEST(CommandOutcomes, AModeThatStaysIsCaughtWhenTheMapModeShowsIt) {
  Script script = quiet_script(GraspMode::both);
  set(script.map, 0, GraspMode::WAM2);
  command(script, 10, 20, HandCommand::WAM1_OPEN);  // WAM1 fails to open: both stays
  set(script.map, 34, GraspMode::both);             // 2.4 s after the window's start
  const std::vector<CommandOutcome> outcomes = outcomes_of(script);
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_EQ(outcomes[0].from, "both");
  EXPECT_EQ(outcomes[0].to, "both");
  EXPECT_DOUBLE_EQ(outcomes[0].start_s, 1.0);  // the window's start: nothing changed
  EXPECT_NEAR(*outcomes[0].caught_after_s, 2.4, 1e-12);
}

TEST(CommandOutcomes, AHandMayActOneWindowLateButNoLater) {
  Script late = quiet_script();
  command(late, 10, 20, HandCommand::WAM2_CLOSE);
  set(late.truth, 29, GraspMode::WAM2);  // 0.9 s after the window: still this command's
  std::vector<CommandOutcome> outcomes = outcomes_of(late);
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_EQ(outcomes[0].to, "WAM2");
  EXPECT_FALSE(outcomes[0].caught_after_s);

  Script later = quiet_script();
  command(later, 10, 20, HandCommand::WAM2_CLOSE);
  set(later.truth, 30, GraspMode::WAM2);  // a full window after: the physics' own change
  outcomes = outcomes_of(later);
  ASSERT_EQ(outcomes.size(), 2u);
  EXPECT_EQ(outcomes[0].to, "empty");
  EXPECT_EQ(outcomes[1].command, "");
  EXPECT_EQ(outcomes[1].to, "WAM2");
}

TrialRecord record(uint64_t index, const std::vector<CommandOutcome>& outcomes,
                   const std::vector<std::string>& faults) {
  TrialRecord r;
  r.index = index;
  r.outcome.details = {{"command_outcomes", to_json(outcomes)}, {"faults", faults}};
  return r;
}

Coverage tally(const std::vector<TrialRecord>& records, const PhaModel& model) {
  CoverageTally tally(model);
  for (const TrialRecord& record : records) tally.add(record);
  return tally.coverage();
}

TEST(Coverage, CountsOutcomesPerFaultAndListsTheModelsOutcomesNeverSeen) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml");
  const CommandOutcome grasp{"WAM2-CLOSE", "empty", "both", 33.0, 1.0};
  const CommandOutcome missed_grasp{"WAM2-CLOSE", "empty", "both", 33.0, std::nullopt};
  const CommandOutcome release{"WAM1-OPEN", "both", "WAM2", 35.0, 0.5};
  std::vector<TrialRecord> records = {record(0, {grasp, release}, {}),
                                      record(1, {missed_grasp, release}, {"dropout"}),
                                      record(2, {grasp}, {"dropout", "glitch"})};
  records.push_back({});  // an errored trial: no outcomes, skipped
  records.back().index = 3;
  const Coverage coverage = tally(records, model);
  EXPECT_EQ(coverage.trials, 3);
  EXPECT_EQ(coverage.fault_kinds, (std::vector<std::string>{"no fault", "dropout", "glitch"}));

  const CoverageEntry* grasps = nullptr;
  int table_entries = 0;
  for (const CoverageEntry& e : coverage.entries) {
    if (e.model_probability > 0.0) ++table_entries;
    if (e.command == "WAM2-CLOSE" && e.from == "empty" && e.to == "both") grasps = &e;
  }
  // Table 1 of configs/pha_model.yaml: 5 + 5 + 3 + 5 entries with p > 0.
  EXPECT_EQ(table_entries, 18);
  ASSERT_NE(grasps, nullptr);
  EXPECT_DOUBLE_EQ(grasps->model_probability, 0.1);
  EXPECT_EQ(grasps->all.occurrences, 3);
  EXPECT_EQ(grasps->all.caught, 2);
  EXPECT_DOUBLE_EQ(grasps->all.delay_sum_s, 2.0);
  EXPECT_EQ(grasps->by_fault.at("no fault").occurrences, 1);
  EXPECT_EQ(grasps->by_fault.at("dropout").occurrences, 2);
  EXPECT_EQ(grasps->by_fault.at("dropout").caught, 1);
  EXPECT_EQ(grasps->by_fault.at("glitch").occurrences, 1);
  EXPECT_EQ(coverage.never_exercised().size(), 16u);
  const nlohmann::json json = coverage.to_json();
  EXPECT_EQ(json["entries"].size(), 2u);
  EXPECT_EQ(json["never_exercised"].size(), 16u);
  for (const nlohmann::json& entry : json["entries"])  // Table 1's order: WAM1-OPEN first
    EXPECT_DOUBLE_EQ(entry["all"]["mean_delay_s"].get<double>(),
                     entry["command"] == "WAM1-OPEN" ? 0.5 : 1.0)
        << entry.dump();
}

TEST(Coverage, RefusesAnOutcomeNamingAModeTheModelDoesNotKnow) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml");
  const std::vector<TrialRecord> records = {
      record(7, {{"WAM2-CLOSE", "empty", "WAM3", 33.0, std::nullopt}}, {})};
  try {
    tally(records, model);
    FAIL() << "an unknown mode was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("trial 7"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("WAM3"), std::string::npos) << error.what();
  }
}

// WAM1 failing to open on an object both hands hold (Table 1's WAM1-OPEN both -> both) happens
// only in the stuck scenario: a campaign without it must list it as never exercised.
std::string campaign_text(const std::string& scenarios) {
  return "name: coverage\nseed: 3\nplant_config: " + kConfigDir +
         "/plant_endpoint.yaml\ntask: " + kConfigDir + "/task.yaml\nmodel: " + kConfigDir +
         "/pha_model.yaml\npolicy: estimate-driven\nscenarios: " + scenarios +
         "\nparameters:\n  object_mass_kg: 2.05\n"
         "  fault.command_delay_s: {probability: 0.5, value: 0.3, nominal: 0.0}\n"
         "suites: []\ntrials: 3\n";
}

bool exercised(const Coverage& coverage, const std::string& command, const std::string& from,
               const std::string& to) {
  for (const CoverageEntry& e : coverage.entries)
    if (e.command == command && e.from == from && e.to == to) return e.all.occurrences > 0;
  return false;
}

TEST(Coverage, ACampaignWithoutStuckTrialsNeverExercisesWam1FailingToOpen) {
  testing::TempDir dir;
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml");
  auto coverage_of = [&](const std::string& scenarios) {
    const HandoverCampaign campaign(
        CampaignConfig::load(dir.write("campaign.yaml", campaign_text(scenarios))));
    std::vector<TrialRecord> records;
    for (uint64_t i = 0; i < 3; ++i) records.push_back({i, campaign(i), 0.0});
    return tally(records, model);
  };
  const Coverage without = coverage_of("[transfer, missed, slipped]");
  EXPECT_FALSE(exercised(without, "WAM1-OPEN", "both", "both")) << without.table();
  EXPECT_TRUE(exercised(without, "WAM1-OPEN", "both", "WAM2")) << without.table();
  EXPECT_TRUE(exercised(without, "WAM1-OPEN", "both", "empty")) << without.table();
  EXPECT_NE(without.table().find("WAM1-OPEN both -> both"), std::string::npos) << without.table();

  const Coverage with = coverage_of("[stuck]");
  EXPECT_TRUE(exercised(with, "WAM1-OPEN", "both", "both")) << with.table();
}

}  // namespace
}  // namespace handover
