#pragma once
// Planner check: does a set-point trajectory stay inside the arm's joint limits and away from
// the elbow singularity (arm straight or folded) along the way? Checked by sampling, following
// the inverse kinematics solution continuously from the start.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/task.hpp"
#include "core/trajectory.hpp"
#include "robot/arm_model.hpp"

namespace handover {

struct InverseKinematicsOptions {
  double tolerance_m = 1e-9;
  int max_iterations = 100;
  double damping_m = 1e-3;  // λ of damped least squares, keeps steps bounded near singularity
};

// Joint angles that put the tool at `position_m` (world) with q3 held at `q3_rad`, found by
// damped Newton iteration on (q1, q2, q4) from `seed_rad`; empty if it does not converge.
// The solution lies on the seed's branch (elbow sign), not necessarily within joint limits.
std::optional<JointVector> solve_position_inverse_kinematics(
    const ArmModel& model, const Eigen::Vector3d& position_m, double q3_rad,
    const JointVector& seed_rad, const InverseKinematicsOptions& options = {});

// As above for starting an arm at a set point; throws std::domain_error, naming the arm, if
// there is no solution from this seed or it violates a joint limit.
JointVector initial_joint_angles(const ArmModel& model, const Eigen::Vector3d& position_m,
                                 double q3_rad, const JointVector& seed_rad);

// The elbow angle q4 at which shoulder, elbow axis and tool line up with the arm stretched out
// (its longest reach): the elbow singularity. Not 0: the ±4.5 cm elbow offsets put it at about
// +0.206 rad for the WAM4; the folded singularity is this plus π.
double straight_elbow_angle_rad(const Wam4Parameters& parameters);

struct ReachabilityOptions {
  double sample_period_s = 0.05;
  // q4 must stay this far from the straight (and folded) elbow angle.
  double elbow_singularity_margin_rad = 0.2;
  // Mass hanging on the tool while the arm holds still at each sample (an uncompensated object):
  // the static torque g(q) + Jᵀ m g e_z must stay within the joint torque limits.
  double held_mass_kg = 0.0;
  // Where the solution starts: elbow bent forward, the branch the WAM works in.
  JointVector seed_rad = JointVector(0.0, 0.5, 0.0, 1.5);
  InverseKinematicsOptions inverse_kinematics;
};

struct ReachabilitySummary {
  bool feasible = true;
  std::string message;  // why not, naming the time and the joint; empty when feasible
  int samples = 0;
  double smallest_elbow_margin_rad = 0.0;  // min distance of q4 to a singular elbow angle
  double smallest_limit_margin_rad = 0.0;  // min distance of any joint to its nearest limit
  int tightest_joint = 0;                  // 1-based joint of that margin
  double tightest_time_s = 0.0;
  double largest_torque_fraction = 0.0;  // max over samples, joints of |static τ| / limit
  JointVector initial_joint_angles_rad = JointVector::Zero();

  std::string BriefReport() const;
};

ReachabilitySummary check_reachability(const ArmModel& model, const Trajectory& trajectory,
                                       const ReachabilityOptions& options = {});

// Throws std::invalid_argument when either arm's scripted set points leave its reach (joint
// limits, the elbow singularity, the torque to hold `held_mass_kg` still on the tool anywhere
// along them: check_reachability), naming `who` (the plant), the arm, the time and the joint,
// and `fix`: what to do about it.
void require_reachable_task(const ArmModel& wam1, const ArmModel& wam2, const Plan& plan,
                            double held_mass_kg, const std::string& who, const std::string& fix);

}  // namespace handover
