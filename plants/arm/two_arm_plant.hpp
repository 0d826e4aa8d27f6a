#pragma once
// The two-arm plant ("arm"): both WAM4 arms, each under the impedance controller of Sec. 3.1
// run at 500 Hz from encoder readings (quantised, offset per trial) with its model's
// gravity-compensation error, torques held between ticks; joint friction; the object as a
// point mass held by stiff grasp springs; WAM2's grasp mode from the task's outcome table.
// One CVODE BDF integration of the whole state.
#include <array>

#include "plants/arm/grasp_attachments.hpp"
#include "plants/arm/two_arm_plant_config.hpp"
#include "plants/plant.hpp"

namespace handover {

// The truth inside a trial, for tests and diagnostics.
struct TwoArmSnapshot {
  std::array<JointVector, 2> joint_angles_rad;
  std::array<JointVector, 2> joint_rates_rad_per_s;
  std::array<JointTorques, 2> torques_N_m;  // the controllers' held torques
  std::array<Eigen::Vector3d, 2> tool_position_m;
  Eigen::Vector3d object_position_m = Eigen::Vector3d::Zero();
  GraspMode mode = GraspMode::empty;
  GraspAttachments attachments;
  // In mode both, |F1 − F2| / 2 of the hands' forces on the object: the squeeze or pull
  // between the grasps, free of the share each carries of the weight. 0 in other modes.
  double internal_force_N = 0.0;
  IntegratorStatistics integrator;
};

// WAM2 driven from outside the plant, as a simulated WAM drives it for the real driver: called
// at each control tick with WAM2's encoder reading (time, angles, rates), it returns the joint
// torques held until the next tick, in place of the plant's own controller for WAM2.
class Wam2Drive {
 public:
  virtual ~Wam2Drive() = default;
  virtual JointTorques tick(double time_s, const JointVector& angles_rad,
                            const JointVector& rates_rad_per_s) = 0;
};

class TwoArmPlant final : public Plant {
 public:
  explicit TwoArmPlant(TwoArmPlantConfig config);
  std::string name() const override { return "arm"; }
  std::vector<std::string> extra_columns() const override;
  const TwoArmPlantConfig& config() const { return config_; }

  TwoArmSnapshot snapshot(const PlantState& state) const;

  // A trial whose WAM2 `drive` controls (it must outlive the trial), stepped by step().
  std::unique_ptr<PlantState> start_driven(const Task& task, const TrialConditions& conditions,
                                           Wam2Drive& drive) const;
  // Advances to `time_s` without sampling: a simulated WAM steps its world tick by tick.
  void step(PlantState& state, const Plan& plan, double time_s) const;

 private:
  std::unique_ptr<PlantState> do_start(const Task& task,
                                       const TrialConditions& conditions) const override;
  void do_advance(PlantState& state, const Plan& plan, double time_s) const override;
  PlantSample do_sample(PlantState& state, const Plan& plan) const override;
  std::unique_ptr<PlantState> start_trial(const Task& task, const TrialConditions& conditions,
                                          Wam2Drive* drive) const;

  TwoArmPlantConfig config_;
};

}  // namespace handover
