#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "properties/campaign_falsification.hpp"
#include "properties/counterexample.hpp"
#include "properties/handover_campaign.hpp"
#include "support/glitch_campaign.hpp"
#include "support/input_error.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

using testing::input_error_message;

std::string campaign_text(const std::string& extra = "") {
  return testing::glitch_campaign_text(extra);
}

CampaignConfig config_from(const testing::TempDir& dir, const std::string& text) {
  return testing::glitch_campaign(dir, text);
}

KeptFailures kept_of(const HandoverCampaign& campaign, const std::vector<TrialRecord>& records,
                     KeptFailureCounts counts = {}) {
  KeptFailures kept(campaign.config(), counts);
  for (const TrialRecord& record : records) kept.add(record.index, record.outcome);
  return kept;
}

TEST(HandoverCampaign, TrialsAreReproducibleFromTheirIndex) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(dir, campaign_text()));
  EXPECT_EQ(campaign.draw_parameters(2), campaign.draw_parameters(2));
  EXPECT_NE(campaign.draw_parameters(2), campaign.draw_parameters(3));
  const auto a = campaign.run(2, campaign.draw_parameters(2)),
             b = campaign.run(2, campaign.draw_parameters(2));
  EXPECT_EQ(a.outcome.verdicts, b.outcome.verdicts);
  EXPECT_EQ(a.outcome.details.dump(), b.outcome.details.dump());
}

TEST(HandoverCampaign, ALargeGlitchFailsAndShrinksToASmallerOne) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(dir, campaign_text()));
  const HandoverTrial nominal = campaign.run(
      0,
      {{"object_mass_kg", 2.05}, {"fault.glitch_time_s", 40.0}, {"fault.glitch_magnitude_m", 0.0}});
  EXPECT_TRUE(nominal.outcome.verdicts.at("z.z_near_setpoint"));
  std::vector<TrialRecord> records;
  for (uint64_t i = 0; i < 4; ++i) records.push_back({i, campaign(i), 0.0});
  const auto found = worst_counterexample(campaign, kept_of(campaign, records), true);
  ASSERT_TRUE(found.has_value()) << "a 30 cm glitch must break a 10 cm bound";
  EXPECT_EQ(found->property, "z.z_near_setpoint");
  const double original = found->original.at("fault.glitch_magnitude_m");
  const double minimal = found->minimal.at("fault.glitch_magnitude_m");
  EXPECT_GE(original, 0.3);
  // The smallest glitch that still fails: the 10 cm bound less the 4 cm sag, give or take
  // the bias, offset and noise of the trial.
  EXPECT_GT(minimal, 0.04);
  EXPECT_LT(minimal, 0.08);
  // The minimal case still fails the same property, and the reproduce command names it.
  EXPECT_FALSE(campaign.run(found->trial, found->minimal).outcome.verdicts.at(found->property));
  EXPECT_NE(found->reproduce.find("--trial " + std::to_string(found->trial)), std::string::npos);
}

// Boolean failures all have robustness −∞: the trial nearest the nominal case is the worst.
TEST(HandoverCampaign, TiedFailuresRankByDistanceFromNominal) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(dir, campaign_text()));
  auto failing = [](uint64_t index, double glitch_m) {
    TrialOutcome outcome;
    outcome.verdicts = {{"task.safe", false}};
    outcome.details = {{"scenario", "transfer"},
                       {"parameters", TrialParameters{{"object_mass_kg", 2.05},
                                                      {"fault.glitch_magnitude_m", glitch_m}}},
                       {"robustness", nlohmann::json::object()}};
    return TrialRecord{index, outcome, 0.0};
  };
  const std::vector<TrialRecord> records = {failing(0, 0.4), failing(1, 0.31), failing(2, 0.35)};
  const auto found = worst_counterexample(campaign, kept_of(campaign, records), false);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->trial, 1u);
  EXPECT_FALSE(found->robustness.has_value());
}

// The kept failures are the K worst of each property and the N failing trials of lowest index,
// whatever order the trials come in; a trial outside them when it arrives stays outside.
TEST(HandoverCampaign, KeptFailuresAreTheWorstPerPropertyAndTheFirstInAnyOrder) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(dir, campaign_text()));
  auto trial = [](uint64_t index, double margin_m) {
    TrialOutcome outcome;
    outcome.verdicts = {{"z.z_near_setpoint", margin_m >= 0.0}, {"outcome.unsafe", false}};
    outcome.details = {{"scenario", "transfer"},
                       {"parameters", TrialParameters{{"fault.glitch_magnitude_m", 0.1}}},
                       {"robustness", {{"z.z_near_setpoint", margin_m}}}};
    return TrialRecord{index, outcome, 0.0};
  };
  // Trials 0..19, failing when odd, with margins falling toward trial 10 and rising after it.
  std::vector<TrialRecord> records;
  for (uint64_t i = 0; i < 20; ++i)
    records.push_back(trial(i, i % 2 ? -1.0 + 0.01 * std::abs(10.0 - i) : 0.5));
  const KeptFailureCounts counts{.worst_per_property = 2, .first_failures = 3};
  std::vector<TrialRecord> reversed(records.rbegin(), records.rend());
  for (const auto& order : {records, reversed}) {
    KeptFailures kept(campaign.config(), counts);
    std::set<uint64_t> admitted;
    for (const TrialRecord& r : order)
      if (kept.add(r.index, r.outcome)) admitted.insert(r.index);
    // Worst two: trials 9 and 11 (margin −0.99), 9 first by index; first three failures: 1, 3, 5.
    const auto& worst = kept.worst().at("z.z_near_setpoint");
    ASSERT_EQ(worst.size(), 2u);
    EXPECT_EQ(worst[0].rank.trial, 9u);
    EXPECT_EQ(worst[1].rank.trial, 11u);
    EXPECT_EQ(kept.trials(), (std::set<uint64_t>{1, 3, 5, 9, 11}));
    EXPECT_EQ(kept.failing_trials(), 10u);
    EXPECT_EQ(kept.worst_of()->second.rank.trial, 9u);
    // What was admitted on arrival covers what is kept at the end.
    for (uint64_t t : kept.trials()) EXPECT_TRUE(admitted.count(t)) << t;
  }
  const KeptFailures all =
      kept_of(campaign, records, {.worst_per_property = 0, .first_failures = {}});
  EXPECT_EQ(all.trials().size(), 10u);
  // With no trace per property the worst is still known, for the counterexample.
  ASSERT_EQ(all.worst().at("z.z_near_setpoint").size(), 1u);
  EXPECT_EQ(all.worst_of()->second.rank.trial, 9u);
  const KeptFailures none =
      kept_of(campaign, records, {.worst_per_property = 0, .first_failures = 0});
  EXPECT_TRUE(none.trials().empty());
}

// Traces are written only for trials that may stay kept, and pruning leaves exactly the kept
// ones, reporting kept trials without a trace.
TEST(HandoverCampaign, FailureTracesKeepOnlyTheKeptTrials) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(dir, campaign_text()));
  const std::string directory = dir.file("failures");
  FailureTraces traces(directory, campaign.config(),
                       {.worst_per_property = 1, .first_failures = 1});
  KeptFailures final_kept(campaign.config(), {.worst_per_property = 1, .first_failures = 1});
  for (uint64_t i = 0; i < 4; ++i) {
    const HandoverTrial run = campaign.run(i, campaign.draw_parameters(i));
    traces.offer(i, run.outcome, run.run.trace);
    final_kept.add(i, run.outcome);
  }
  ASSERT_GT(final_kept.failing_trials(), 0u) << "the campaign's 30 cm glitches must fail";
  std::set<uint64_t> kept = final_kept.trials();
  kept.insert(99);  // kept, but never run here
  EXPECT_EQ(traces.prune(kept), std::vector<uint64_t>{99});
  std::set<uint64_t> on_disk;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    on_disk.insert(std::stoull(entry.path().stem().string().substr(6)));
  EXPECT_EQ(on_disk, final_kept.trials());
}

// The glitch's size is the only parameter drawn over a range; the bound's margin is smallest
// at the largest glitch, 0.4 m: 0.1 m less the glitch and the sag.
TEST(HandoverCampaign, FalsificationFindsTheLargestGlitch) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(dir, campaign_text()));
  FalsificationOptions options;
  options.samples = 4;
  options.max_evaluations = 16;
  const CampaignFalsification found = falsify(campaign, "z.z_near_setpoint", 0, options);
  EXPECT_EQ(found.varied, std::vector<std::string>{"fault.glitch_magnitude_m"});
  EXPECT_NEAR(found.parameters.at("fault.glitch_magnitude_m"), 0.4, 0.01);
  EXPECT_NEAR(found.robustness, 0.1 - 0.4 - 0.04, 0.02);
  EXPECT_LE(found.evaluations, 16u);  // converged at the bound before the budget
  EXPECT_NE(found.reproduce.find("--set fault.glitch_magnitude_m="), std::string::npos);
  EXPECT_THROW(falsify(campaign, "z.no_such_property", 0, options), std::invalid_argument);
}

// PSO evaluates each generation as a batch of trials on the executor's threads: the search, and
// when it first failed, do not depend on how many threads ran the batches.
TEST(HandoverCampaign, FalsificationIsTheSameOnAnyNumberOfThreads) {
  testing::TempDir dir;
  const HandoverCampaign campaign(
      config_from(dir, testing::glitch_campaign_text("", "[0.0, 0.1]")));
  FalsificationOptions options;
  options.optimiser = Optimiser::pso;
  options.population = 7;
  options.max_evaluations = 21;
  const CampaignFalsification one = falsify(campaign, "z.z_near_setpoint", 0, options, 1);
  const CampaignFalsification two = falsify(campaign, "z.z_near_setpoint", 0, options, 2);
  EXPECT_EQ(one.evaluations, 21u);
  EXPECT_EQ(two.parameters, one.parameters);
  EXPECT_EQ(two.robustness, one.robustness);
  EXPECT_EQ(two.first_failure, one.first_failure);
  EXPECT_LT(one.robustness, 0.0);  // glitches above about 6 cm break the 10 cm bound
}

TEST(HandoverCampaign, RejectsBadCampaignFiles) {
  testing::TempDir dir;
  EXPECT_THROW(config_from(dir, campaign_text("target_half_width: 0.1\n")),
               InputError);  // two sizes
  EXPECT_THROW(config_from(dir, campaign_text() + "parameters2: {}\n"), InputError);
  std::string unknown = campaign_text();
  unknown.replace(unknown.find("fault.glitch_time_s"), 19, "fault.glitch_when_s");
  try {
    config_from(dir, unknown);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "unknown parameter 'fault.glitch_when_s'; known: object_mass_kg"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(HandoverCampaign(config_from(dir, campaign_text() + "plant: bullet\n")), InputError);
}

// campaign_text's 13 lines, then `requirements:` on line 14 and its first entry on line 15.
std::string with_requirements(const std::string& entries) {
  return campaign_text("requirements:\n" + entries);
}

TEST(HandoverCampaign, ReadsRequirementsInFileOrder) {
  testing::TempDir dir;
  const CampaignConfig config = config_from(
      dir, with_requirements("  z.z_near_setpoint: {at_least: 0.5}\n  task.safe: {at_least: 1}\n"
                             "  outcome.unsafe: {at_most: 0.05}\n"));
  ASSERT_EQ(config.requirements.size(), 3u);
  EXPECT_EQ(config.requirements[2].bound, Requirement::Bound::at_most);
  EXPECT_EQ(config.requirements[2].threshold, 0.05);
  EXPECT_EQ(config.requirements[0].bound, Requirement::Bound::at_least);
  EXPECT_EQ(config.requirements[0].property, "z.z_near_setpoint");
  EXPECT_EQ(config.requirements[0].threshold, 0.5);
  EXPECT_EQ(config.requirements[1].property, "task.safe");
  EXPECT_EQ(config.requirements[1].threshold, 1.0);
  const HandoverCampaign campaign(config);
  EXPECT_EQ(campaign.runner_options("out", 1).requirements.size(), 3u);
}

TEST(HandoverCampaign, RejectsBadRequirementsAtTheirLineAndKey) {
  testing::TempDir dir;
  auto error = [&](const std::string& entries) {
    const std::string message = input_error_message(
        [&] { HandoverCampaign campaign(config_from(dir, with_requirements(entries))); });
    return message.substr(message.find("campaign.yaml"));
  };
  EXPECT_EQ(error("  task.safe: {at_least: 1.5}\n"),
            "campaign.yaml:15: field 'requirements.task.safe.at_least': value 1.5 outside the "
            "allowed range [0, 1]");
  EXPECT_EQ(error("  task.safe: {at_least: .nan}\n"),
            "campaign.yaml:15: field 'requirements.task.safe.at_least': expected a finite number");
  EXPECT_EQ(error("  task.safe: 0.9\n"),
            "campaign.yaml:15: field 'requirements.task.safe': expected a mapping");
  EXPECT_EQ(
      error("  task.safe: {at_least: 0.9}\n  z.z_near_setpoint: {at_least: 0.9, at_most: 1}\n"),
      "campaign.yaml:16: field 'requirements.z.z_near_setpoint.at_most': give at_least or "
      "at_most, not both");
  EXPECT_EQ(error("  task.safe: {atleast: 0.9}\n"),
            "campaign.yaml:15: field 'requirements.task.safe.at_least': missing required field; "
            "found the unknown key 'atleast': did you mean 'at_least'?");
  EXPECT_EQ(error("  task.safe: {at_least: 0.9}\n  task.saef: {at_least: 0.9}\n"),
            "campaign.yaml:16: field 'requirements.task.saef': unknown property 'task.saef'; did "
            "you mean 'task.safe'?");
  // Nothing near: the names the campaign reports. Its only scenario is transfer, so the stuck
  // scenario's requirement is not among them.
  EXPECT_EQ(error("  task.aborts_a_stuck_transfer: {at_least: 0.9}\n"),
            "campaign.yaml:15: field 'requirements.task.aborts_a_stuck_transfer': unknown property "
            "'task.aborts_a_stuck_transfer'; the campaign reports outcome.aborted-safely, "
            "outcome.delivered, outcome.dropped, outcome.unsafe, task.delivers_a_good_transfer, "
            "task.safe, z.z_near_setpoint");
  EXPECT_EQ(error("  task.safe: {at_least: 0.9}\n  task.safe: {at_least: 0.95}\n"),
            "campaign.yaml:16: field 'requirements.task.safe': given twice in this mapping; give "
            "each name once");
  const std::string empty =
      input_error_message([&] { config_from(dir, campaign_text("requirements: {}\n")); });
  EXPECT_NE(empty.find(":14: field 'requirements': expected at least one requirement"),
            std::string::npos)
      << empty;
}

// Every verdict a trial reports is a name a requirement may give.
TEST(HandoverCampaign, PropertyNamesCoverEveryReportedVerdict) {
  testing::TempDir dir;
  std::string text = campaign_text();
  text.replace(text.find("scenarios: [transfer]"), 21,
               "scenarios: [transfer, missed, stuck, slipped]");
  const HandoverCampaign campaign(config_from(dir, text));
  const std::vector<std::string> names = campaign.property_names();
  for (uint64_t trial = 0; trial < 4; ++trial)
    for (const auto& [name, holds] : campaign(trial).verdicts)
      EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  EXPECT_NE(std::find(names.begin(), names.end(), "task.aborts_a_stuck_transfer"), names.end());
}

// Requirements judge the trials without changing them: new thresholds resume the same trials.
TEST(HandoverCampaign, RequirementsAreNotPartOfTheFingerprint) {
  testing::TempDir dir;
  auto fingerprint = [&](const std::string& text) {
    return HandoverCampaign(config_from(dir, text)).runner_options("out", 1).fingerprint;
  };
  const std::string plain = fingerprint(campaign_text());
  EXPECT_EQ(fingerprint(with_requirements("  task.safe: {at_least: 0.9}\n")), plain);
  EXPECT_EQ(fingerprint(with_requirements("  task.safe: {at_least: 0.5}\n")), plain);
  std::string more_trials = campaign_text();
  more_trials.replace(more_trials.find("trials: 4"), 9, "trials: 5");
  EXPECT_NE(fingerprint(more_trials), plain);
}

std::string with_parameter(const std::string& line) {
  std::string text = campaign_text();
  text.replace(text.find("parameters:\n"), 12, "parameters:\n  " + line + "\n");
  return text;
}

TEST(HandoverCampaign, PlantParametersMustNameNumbersThePlantAccepts) {
  testing::TempDir dir;
  const std::string unknown = input_error_message(
      [&] { config_from(dir, with_parameter("plant.unmodelled_effects.friction: 1.0")); });
  EXPECT_NE(unknown.find(
                "field 'parameters.plant.unmodelled_effects.friction': the endpoint plant rejects "
                "plant.unmodelled_effects.friction = 1: "),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("no number here to set; the numbers of this file: impedance.wam1_mass_kg"),
            std::string::npos)
      << unknown;
  const std::string negative = input_error_message([&] {
    config_from(dir,
                with_parameter("plant.unmodelled_effects.coulomb_friction_N: {uniform: [-1, 1]}"));
  });
  EXPECT_NE(negative.find("rejects plant.unmodelled_effects.coulomb_friction_N = -1: "),
            std::string::npos)
      << negative;
  EXPECT_NE(negative.find("outside the allowed range [0, inf)"), std::string::npos) << negative;
}

// Encoder noise scaled by s: with one seed the noise draws are the same numbers times s, and
// before the executive's decision (46 s) nothing else depends on them.
TEST(HandoverCampaign, TheNoiseLevelScalesTheEncoderNoise) {
  testing::TempDir dir;
  const HandoverCampaign campaign(
      config_from(dir, with_parameter("plant_scale.encoder_noise: {uniform: [0.5, 3.0]}")));
  auto positions = [&](double scale) {
    TrialParameters p = campaign.draw_parameters(1);
    p["plant_scale.encoder_noise"] = scale;
    p["fault.glitch_magnitude_m"] = 0.0;
    return campaign.run(1, p).run.trace;
  };
  const Trace quiet = positions(0.0), nominal = positions(1.0), loud = positions(3.0);
  double sum_squares = 0.0;
  size_t count = 0;
  for (size_t row = 0; row < 400; ++row) {
    const Eigen::Vector3d noise = nominal.samples[row].position_m - quiet.samples[row].position_m;
    const Eigen::Vector3d tripled = loud.samples[row].position_m - quiet.samples[row].position_m;
    EXPECT_LE((tripled - 3.0 * noise).norm(), 1e-12) << row;
    sum_squares += noise.squaredNorm();
    count += 3;
  }
  // σ = 1 mm in configs/plant_endpoint.yaml; 1200 draws give it within a few per cent.
  EXPECT_NEAR(std::sqrt(sum_squares / count), 0.001, 0.0001);
}

// fault.command_delay_s: the plant's grasp changes that much later, the recorded command not.
TEST(HandoverCampaign, TheCommandDelayIsACampaignParameter) {
  testing::TempDir dir;
  const HandoverCampaign campaign(config_from(
      dir, with_parameter("fault.command_delay_s: {uniform: [0.2, 0.5], nominal: 0.0}")));
  TrialParameters p = campaign.draw_parameters(0);
  ASSERT_GE(p.at("fault.command_delay_s"), 0.2);
  auto first_change_s = [&](double delay_s) {
    p["fault.command_delay_s"] = delay_s;
    const Trace trace = campaign.run(0, p).run.trace;
    for (const TraceSample& s : trace.samples)
      if (s.mode != trace.samples.front().mode) return s.time_s;
    return -1.0;
  };
  EXPECT_NEAR(first_change_s(0.3) - first_change_s(0.0), 0.3, 1e-9);
}

// The same campaign on the two-arm plant, with one of its own numbers drawn per trial.
TEST(HandoverCampaign, RunsOnTheArmPlant) {
  testing::TempDir dir;
  std::string text = with_parameter(
      "plant_scale.effects.encoder_offset_sigma_rad: {uniform: [0.5, 1.5], nominal: 1.0}");
  text.replace(text.find("plant_config: "), 14, "plant: arm\nplant_config: ");
  text.replace(text.find("plant_endpoint.yaml"), 19, "plant_arm.yaml");
  text.replace(text.find("/task.yaml"), 10, "/task_arm.yaml");
  text.replace(text.find("scenarios: [transfer]"), 21, "scenarios: [transfer, stuck]");
  text.replace(text.find("{uniform: [0.3, 0.4], nominal: 0.0}"), 35, "0.0");  // no glitch
  const HandoverCampaign campaign(config_from(dir, text));
  const HandoverTrial transfer = campaign.run(0, campaign.draw_parameters(0));
  EXPECT_EQ(transfer.outcome.details["task_outcome"], "delivered");
  EXPECT_TRUE(transfer.outcome.verdicts.at("z.z_near_setpoint"));
  EXPECT_GE(transfer.run.trace.extra_column("internal_force_N"), 0);  // the arm plant's columns
  const HandoverTrial stuck = campaign.run(1, campaign.draw_parameters(1));
  EXPECT_EQ(stuck.outcome.details["task_outcome"], "aborted-safely");
}

}  // namespace
}  // namespace handover
