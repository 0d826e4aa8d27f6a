#pragma once
// Test support: a trace written as WAM2's libbarrett log would record it (exportCSV layout: no
// header, 6 significant digits; time, q1..q4, q̇1..q̇4, τ1..τ4, tool x, y, z in the base frame,
// tool quaternion w, x, y, z), the joints found by inverse kinematics with q3 from the task.
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/task.hpp"
#include "core/trace.hpp"
#include "robot/arm_model.hpp"
#include "robot/reachability.hpp"

namespace handover::testing {

inline void write_libbarrett_log(const Trace& trace, const Task& task, const ArmModel& arm,
                                 double clock_start_s, const std::string& path) {
  std::ofstream out(path);
  out.precision(6);  // exportCSV's default stream precision
  JointVector seed(0.0, 0.5, 0.0, 1.5);
  const Eigen::Isometry3d world_to_base = arm.parameters().base_in_world.inverse();
  for (const TraceSample& s : trace.samples) {
    const SetPoint setpoint = task.plan.wam2.sample(s.time_s);
    const auto q = solve_position_inverse_kinematics(arm, s.position_m, setpoint.q3_rad, seed);
    if (!q) throw std::runtime_error("no inverse kinematics at " + std::to_string(s.time_s) + " s");
    seed = *q;
    // ẋ = J q̇ with q̇3 the task's: solve for q̇1, q̇2, q̇4.
    const PositionJacobian J = arm.position_jacobian(*q);
    Eigen::Matrix3d J124;
    J124 << J.col(0), J.col(1), J.col(3);
    const Eigen::Vector3d rates =
        J124.partialPivLu().solve(s.velocity_m_per_s - J.col(2) * setpoint.q3_rate_rad_per_s);
    const JointVector joint_rates(rates[0], rates[1], setpoint.q3_rate_rad_per_s, rates[2]);
    const JointTorques torques = arm.gravity_torques(*q);
    const Eigen::Vector3d tool = world_to_base * arm.tool_position_m(*q);
    const Eigen::Quaterniond orientation(world_to_base.rotation() *
                                         arm.tool_orientation(*q).toRotationMatrix());
    out << clock_start_s + s.time_s;
    for (const JointVector* v : {&*q, &joint_rates, &torques})
      for (int j = 0; j < 4; ++j) out << ',' << (*v)[j];
    out << ',' << tool.x() << ',' << tool.y() << ',' << tool.z() << ',' << orientation.w() << ','
        << orientation.x() << ',' << orientation.y() << ',' << orientation.z() << '\n';
  }
}

}  // namespace handover::testing
