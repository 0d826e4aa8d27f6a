#pragma once
// The Bullet contact plant ("bullet"): both WAM4 arms as Bullet multibodies under the shared
// impedance controller at its 500 Hz from encoder readings (quantised, offset per trial), each
// with a two-pad hand closing and opening over closing_time_s on the task's hand commands
// (at an instant drawn inside each window); the object a rigid box held only by the pads' friction.
// WAM2's true mode is read from the contacts (contact_mode.hpp), never from the task's outcome
// table: missed grasps, stuck fingers and slips happen or not by physics, from the trial's
// drawn conditions and the scenario's cause (bullet_plant_config.hpp).
#include <array>

#include "plants/bullet/bullet_plant_config.hpp"
#include "plants/bullet/bullet_scene.hpp"
#include "plants/plant.hpp"

namespace handover {

// What a trial drew, on every row of its trace (the extra columns named wam*_friction, ...):
// the record of why a trial failed.
struct BulletTrialPhysics {
  std::array<JointVector, 2> encoder_offset_rad = {JointVector::Zero(), JointVector::Zero()};
  std::array<double, 2> friction = {0.8, 0.8};
  std::array<double, 2> grip_force_N = {40.0, 40.0};
  double object_mass_kg = 2.05;
  bool wam1_stuck_closed = false;
};

struct BulletSnapshot {
  std::array<JointVector, 2> joint_angles_rad;
  std::array<Eigen::Vector3d, 2> tool_position_m;
  std::array<double, 2> normal_force_N = {0.0, 0.0};  // each hand's pads on the object
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();
  GraspMode mode = GraspMode::empty;
  BulletTrialPhysics physics;
};

// What a debug view draws of a trial at its state's time (docs/bullet_plant.md, "Looking at
// a run"): every box of the scene (BulletScene::boxes) and each arm's chain, WAM1's first.
struct BulletView {
  double time_s = 0.0;
  GraspMode mode = GraspMode::empty;
  std::vector<SceneBox> boxes;
  std::array<std::vector<Eigen::Vector3d>, 2> arm_chains_m;
};

class BulletPlant final : public Plant {
 public:
  explicit BulletPlant(BulletPlantConfig config);
  std::string name() const override { return "bullet"; }
  std::vector<std::string> extra_columns() const override;
  std::optional<TransferOutcome> physical_outcome(const Trace& trace) const override;
  const BulletPlantConfig& config() const { return config_; }

  // The conditions a trial of this scenario runs under (randomisation, then the cause).
  BulletTrialPhysics trial_physics(const Scenario& scenario,
                                   const TrialConditions& conditions) const;
  BulletSnapshot snapshot(const PlantState& state) const;
  BulletView view(const PlantState& state) const;

 private:
  std::unique_ptr<PlantState> do_start(const Task& task,
                                       const TrialConditions& conditions) const override;
  void do_advance(PlantState& state, const Plan& plan, double time_s) const override;
  PlantSample do_sample(PlantState& state, const Plan& plan) const override;

  BulletPlantConfig config_;
};

}  // namespace handover
