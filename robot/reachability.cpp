#include "robot/reachability.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace handover {
namespace {

constexpr int kElbowJoint = 3;
constexpr int kTwistJoint = 2;
constexpr double kLargestStepRad = 0.5;  // keeps Newton on the seed's branch

std::string format(const char* pattern, auto... values) {
  char text[512];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

// The angle of a vector's projection onto the xy plane.
double planar_angle_rad(const Eigen::Vector3d& vector) {
  return std::atan2(vector.y(), vector.x());
}

Eigen::Isometry3d dh_transform(const DhRow& row) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translate(Eigen::Vector3d(row.a_m, 0.0, row.d_m));
  transform.rotate(Eigen::AngleAxisd(row.alpha_rad, Eigen::Vector3d::UnitX()));
  return transform;
}

// Distance of q4 to the nearer of the straight and folded elbow angles.
double elbow_margin_rad(double straight_rad, double elbow_rad) {
  const double offset = std::remainder(elbow_rad - straight_rad, std::numbers::pi);
  return std::abs(offset);
}

// Distance of joint `index` to its nearer limit (negative outside).
double limit_margin_rad(const Wam4Parameters& parameters, const JointVector& angles_rad,
                        int index) {
  const ArmJoint& joint = parameters.joints[index];
  return std::min(angles_rad(index) - joint.lower_limit_rad,
                  joint.upper_limit_rad - angles_rad(index));
}

// Why these angles are unacceptable, or empty.
std::string violation(const Wam4Parameters& parameters, const JointVector& angles_rad,
                      double elbow_margin_limit_rad) {
  for (int i = 0; i < kArmJointCount; ++i)
    if (limit_margin_rad(parameters, angles_rad, i) < 0.0)
      return format("joint %d at %.3f rad is outside its limits [%.3f, %.3f] rad", i + 1,
                    angles_rad(i), parameters.joints[i].lower_limit_rad,
                    parameters.joints[i].upper_limit_rad);
  const double straight_rad = straight_elbow_angle_rad(parameters);
  if (elbow_margin_rad(straight_rad, angles_rad(kElbowJoint)) < elbow_margin_limit_rad)
    return format(
        "joint 4 (elbow) at %.3f rad is within %.3f rad of the elbow singularity "
        "(straight at %.3f rad, folded at %.3f rad)",
        angles_rad(kElbowJoint), elbow_margin_limit_rad, straight_rad,
        std::remainder(straight_rad + std::numbers::pi, 2.0 * std::numbers::pi));
  return {};
}

// Torques that hold the arm still with `held_mass_kg` hanging on its tool.
JointTorques static_torques_N_m(const ArmModel& model, const JointVector& angles_rad,
                                double held_mass_kg) {
  const Eigen::Vector3d weight_N(0.0, 0.0, -held_mass_kg * model.parameters().gravity_m_per_s2);
  return model.gravity_torques(angles_rad) -
         model.position_jacobian(angles_rad).transpose() * weight_N;
}

}  // namespace

// In link 3's frame the elbow axis is z: the arm is straight when the shoulder (link 2's
// origin) and the tool point lie on opposite sides of it along one line through the axis.
double straight_elbow_angle_rad(const Wam4Parameters& parameters) {
  const Eigen::Vector3d shoulder = dh_transform(parameters.joints[2].dh).inverse().translation();
  const Eigen::Vector3d tool_at_zero =
      dh_transform(parameters.joints[3].dh) * dh_transform(parameters.tool).translation();
  return std::remainder(
      planar_angle_rad(shoulder) + std::numbers::pi - planar_angle_rad(tool_at_zero),
      2.0 * std::numbers::pi);
}

std::optional<JointVector> solve_position_inverse_kinematics(
    const ArmModel& model, const Eigen::Vector3d& position_m, double q3_rad,
    const JointVector& seed_rad, const InverseKinematicsOptions& options) {
  static constexpr int kFreeJoints[3] = {0, 1, kElbowJoint};  // q3 is given
  JointVector angles = seed_rad;
  angles(kTwistJoint) = q3_rad;
  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    const Eigen::Vector3d error = position_m - model.tool_position_m(angles);
    if (error.norm() < options.tolerance_m) return angles;
    const PositionJacobian full = model.position_jacobian(angles);
    Eigen::Matrix3d jacobian;
    for (int column = 0; column < 3; ++column) jacobian.col(column) = full.col(kFreeJoints[column]);
    // Damped least squares: Δ = Jᵀ (J Jᵀ + λ² I)⁻¹ e.
    const Eigen::Matrix3d damped =
        jacobian * jacobian.transpose() +
        options.damping_m * options.damping_m * Eigen::Matrix3d::Identity();
    Eigen::Vector3d step = jacobian.transpose() * damped.ldlt().solve(error);
    if (step.norm() > kLargestStepRad) step *= kLargestStepRad / step.norm();
    for (int column = 0; column < 3; ++column) angles(kFreeJoints[column]) += step(column);
  }
  return std::nullopt;
}

JointVector initial_joint_angles(const ArmModel& model, const Eigen::Vector3d& position_m,
                                 double q3_rad, const JointVector& seed_rad) {
  const Wam4Parameters& parameters = model.parameters();
  const std::optional<JointVector> angles =
      solve_position_inverse_kinematics(model, position_m, q3_rad, seed_rad);
  const std::string where =
      format("%s: set point (%.3f, %.3f, %.3f) m, q3 %.3f rad: ", parameters.name.c_str(),
             position_m.x(), position_m.y(), position_m.z(), q3_rad);
  if (!angles) throw std::domain_error(where + "out of reach (inverse kinematics failed)");
  const std::string problem = violation(parameters, *angles, 0.0);
  if (!problem.empty()) throw std::domain_error(where + problem);
  return *angles;
}

ReachabilitySummary check_reachability(const ArmModel& model, const Trajectory& trajectory,
                                       const ReachabilityOptions& options) {
  const Wam4Parameters& parameters = model.parameters();
  const double start_s = trajectory.waypoints().front().time_s;
  const double end_s = trajectory.waypoints().back().time_s;
  ReachabilitySummary summary;
  summary.smallest_elbow_margin_rad = std::numeric_limits<double>::infinity();
  summary.smallest_limit_margin_rad = std::numeric_limits<double>::infinity();
  JointVector angles = options.seed_rad;
  for (int sample = 0;; ++sample) {
    const double time_s = std::min(start_s + sample * options.sample_period_s, end_s);
    const SetPoint set_point = trajectory.sample(time_s);
    const std::optional<JointVector> solution = solve_position_inverse_kinematics(
        model, set_point.position_m, set_point.q3_rad, angles, options.inverse_kinematics);
    summary.samples = sample + 1;
    if (!solution) {
      summary.feasible = false;
      summary.message = format(
          "%s: at t = %.2f s the set point (%.3f, %.3f, %.3f) m is out of "
          "reach (inverse kinematics failed)",
          parameters.name.c_str(), time_s, set_point.position_m.x(), set_point.position_m.y(),
          set_point.position_m.z());
      return summary;
    }
    angles = *solution;
    if (sample == 0) summary.initial_joint_angles_rad = angles;
    const std::string problem = violation(parameters, angles, options.elbow_singularity_margin_rad);
    if (!problem.empty()) {
      summary.feasible = false;
      summary.message = format("%s: at t = %.2f s ", parameters.name.c_str(), time_s) + problem;
      return summary;
    }
    const JointTorques torques = static_torques_N_m(model, angles, options.held_mass_kg);
    const JointTorques fractions = torques.cwiseAbs().cwiseQuotient(parameters.torque_limits_N_m());
    int joint = 0;
    summary.largest_torque_fraction =
        std::max(summary.largest_torque_fraction, fractions.maxCoeff(&joint));
    if (fractions(joint) > 1.0) {
      summary.feasible = false;
      summary.message = format(
          "%s: at t = %.2f s joint %d needs %.2f N·m to hold still with %.3f kg on the "
          "tool, above its %.2f N·m limit",
          parameters.name.c_str(), time_s, joint + 1, torques(joint), options.held_mass_kg,
          parameters.joints[joint].torque_limit_N_m);
      return summary;
    }
    summary.smallest_elbow_margin_rad =
        std::min(summary.smallest_elbow_margin_rad,
                 elbow_margin_rad(straight_elbow_angle_rad(parameters), angles(kElbowJoint)));
    for (int i = 0; i < kArmJointCount; ++i) {
      const double margin = limit_margin_rad(parameters, angles, i);
      if (margin < summary.smallest_limit_margin_rad) {
        summary.smallest_limit_margin_rad = margin;
        summary.tightest_joint = i + 1;
        summary.tightest_time_s = time_s;
      }
    }
    if (time_s >= end_s) return summary;
  }
}

std::string ReachabilitySummary::BriefReport() const {
  if (!feasible) return "infeasible: " + message;
  return format(
      "feasible over %d samples; q4 at least %.3f rad from the elbow singularity; "
      "tightest joint limit: joint %d, %.3f rad to spare at t = %.2f s; static torque "
      "up to %.0f %% of a limit",
      samples, smallest_elbow_margin_rad, tightest_joint, smallest_limit_margin_rad,
      tightest_time_s, 100.0 * largest_torque_fraction);
}

void require_reachable_task(const ArmModel& wam1, const ArmModel& wam2, const Plan& plan,
                            double held_mass_kg, const std::string& who, const std::string& fix) {
  ReachabilityOptions options;
  options.held_mass_kg = held_mass_kg;
  for (const auto& [model, set_points] :
       {std::pair{&wam1, &plan.wam1}, std::pair{&wam2, &plan.wam2}}) {
    const ReachabilitySummary summary = check_reachability(*model, *set_points, options);
    if (!summary.feasible)
      throw std::invalid_argument(
          who + ": the task's set points are out of reach: " + summary.message + "; " + fix);
  }
}

}  // namespace handover
