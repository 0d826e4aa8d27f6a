// The frames file of a Bullet run with the estimator in the loop (12 s: through WAM1's grasp):
// one frame per trace sample, at its time, with its true mode and command; the object's box
// where the trace's object columns put it; each arm's chain ending at the tool position of the
// arm model's forward kinematics; and an open hand's pads either side of its grasp point.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "plants/bullet/bullet_frames.hpp"
#include "robot/arm_model.hpp"
#include "simulation/online_trial.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

Eigen::Vector3d vector_of(const nlohmann::json& value) {
  return {value.at(0).get<double>(), value.at(1).get<double>(), value.at(2).get<double>()};
}

struct FramesRun {
  OnlineTrial trial;
  std::vector<BulletSnapshot> truth;  // the plant at each sample, beside its view
  nlohmann::json frames;
};

FramesRun run_with_frames(const BulletPlant& plant, const std::string& path) {
  Task task = TaskConfig::load(kConfigDir + "/task_bullet.yaml").task("transfer");
  task.plan.duration_s = 12.0;
  const DiscreteModel model = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05));
  FramesRun run;
  std::vector<BulletView> views;
  OnlineTrialOptions options;
  options.on_sample = [&](const PlantState& state) {
    views.push_back(plant.view(state));
    run.truth.push_back(plant.snapshot(state));
  };
  run.trial = run_online_trial(plant, plant.config().arms.sample_period_s, task, model,
                               {2.05, 5, 1}, options);
  write_bullet_frames(views, run.trial.trace, path);
  std::ifstream(path) >> run.frames;
  return run;
}

TEST(BulletFrames, AgreeWithTheTraceTheArmModelAndTheOpenHand) {
  const BulletPlant plant(BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml"));
  const BulletPlantConfig& config = plant.config();
  const testing::TempDir directory;
  const FramesRun run = run_with_frames(plant, directory.file("frames.json"));
  const Trace& trace = run.trial.trace;
  EXPECT_EQ(run.frames.at("format"), "handover-bullet-frames");
  const nlohmann::json& frames = run.frames.at("frames");
  ASSERT_EQ(frames.size(), trace.samples.size());
  const std::array<ArmModel, 2> models = {ArmModel(config.arms.wam1), ArmModel(config.arms.wam2)};
  const std::array<std::string, 2> arms = {"wam1", "wam2"};
  const std::array<int, 2> shut_columns = {trace.extra_column("wam1_pads_shut"),
                                           trace.extra_column("wam2_pads_shut")};
  const HandSettings& hand = config.hand.pads;
  const double pad_offset = 0.5 * hand.open_gap_m + hand.pad_half_extents_m.y();
  std::array<int, 2> open_frames = {0, 0};
  std::array<bool, 2> ever_shut = {false, false};
  const int column = trace.extra_column("object_x_m");
  ASSERT_GE(column, 0);
  for (size_t k = 0; k < frames.size(); ++k) {
    const nlohmann::json& frame = frames[k];
    const TraceSample& sample = trace.samples[k];
    EXPECT_DOUBLE_EQ(frame.at("time_s").get<double>(), sample.time_s) << k;
    EXPECT_EQ(frame.at("mode"), to_string(*sample.mode)) << k;
    EXPECT_EQ(
        frame.at("command").is_null() ? std::string() : frame.at("command").get<std::string>(),
        sample.command ? std::string(to_string(*sample.command)) : std::string())
        << k;
    std::vector<nlohmann::json> objects, pads[2];
    for (const nlohmann::json& box : frame.at("boxes")) {
      if (box.at("kind") == "object") objects.push_back(box);
      if (box.at("kind") == "pad") pads[box.at("hand") == "wam1" ? 0 : 1].push_back(box);
    }
    ASSERT_EQ(objects.size(), 1u) << k;
    const Eigen::Vector3d traced(trace.extra(k, column), trace.extra(k, column + 1),
                                 trace.extra(k, column + 2));
    EXPECT_LT((vector_of(objects[0].at("position_m")) - traced).norm(), 1e-12) << k;
    const nlohmann::json& q = objects[0].at("orientation_wxyz");
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(q.at(i).get<double>(), trace.extra(k, column + 3 + i), 1e-12) << k;
    for (int arm = 0; arm < 2; ++arm) {
      const nlohmann::json& chain = frame.at("arms").at(arms[arm]);
      ASSERT_EQ(chain.size(), static_cast<size_t>(kArmJointCount + 2));
      const JointVector& angles = run.truth[k].joint_angles_rad[arm];
      EXPECT_LT((vector_of(chain.back()) - models[arm].tool_position_m(angles)).norm(), 1e-9) << k;
      ASSERT_EQ(pads[arm].size(), 2u) << k;
      // Open since the start: the pads rest at their open stops.
      ever_shut[arm] = ever_shut[arm] || trace.extra(k, shut_columns[arm]) > 0.5;
      if (ever_shut[arm]) continue;
      ++open_frames[arm];
      const Eigen::Isometry3d tool = Eigen::Translation3d(models[arm].tool_position_m(angles)) *
                                     models[arm].tool_orientation(angles);
      const Eigen::Vector3d grasp = tool * hand.grasp_center_in_tool_m;
      const Eigen::Vector3d across = tool.linear() * Eigen::Vector3d::UnitY();
      const Eigen::Vector3d a = vector_of(pads[arm][0].at("position_m")),
                            b = vector_of(pads[arm][1].at("position_m"));
      EXPECT_LT((0.5 * (a + b) - grasp).norm(), 2e-4) << arms[arm] << " at " << sample.time_s;
      EXPECT_NEAR((a - grasp).dot(across), pad_offset, 2e-4)
          << arms[arm] << " at " << sample.time_s;
      EXPECT_NEAR((b - grasp).dot(across), -pad_offset, 2e-4)
          << arms[arm] << " at " << sample.time_s;
    }
  }
  EXPECT_GT(open_frames[0], 50);                               // until WAM1-CLOSE at about 10 s
  EXPECT_EQ(open_frames[1], static_cast<int>(frames.size()));  // WAM2's hand is open throughout
}

}  // namespace
}  // namespace handover
