#include "plants/arm/encoder_observation.hpp"

#include <cmath>

namespace handover {

JointVector encoder_angles(const Wam4Parameters& arm, const JointVector& true_angles_rad,
                           const JointVector& offset_rad) {
  JointVector measured;
  for (int j = 0; j < kArmJointCount; ++j) {
    const double counts = arm.joints[j].encoder_counts_per_rad;
    measured(j) = std::round((true_angles_rad(j) + offset_rad(j)) * counts) / counts;
  }
  return measured;
}

TraceSample encoder_trace_sample(const ArmModel& wam2, const JointVector& measured_angles_rad,
                                 const JointVector& rates_rad_per_s, const EncoderNoise& noise,
                                 RandomStream& stream, const Task& task, double time_s,
                                 double plant_time_s, GraspMode mode) {
  const Eigen::Vector3d position = wam2.tool_position_m(measured_angles_rad);
  const Eigen::Vector3d velocity = wam2.position_jacobian(measured_angles_rad) * rates_rad_per_s;
  TraceSample sample;
  sample.time_s = time_s;
  for (int i = 0; i < 3; ++i)
    sample.position_m[i] = position[i] + stream.normal(0.0, noise.position_sigma_m);
  for (int i = 0; i < 3; ++i)
    sample.velocity_m_per_s[i] = velocity[i] + stream.normal(0.0, noise.velocity_sigma_m_per_s);
  sample.setpoint1_m = task.wam1.sample(plant_time_s).position_m;
  sample.setpoint2_m = task.wam2.sample(plant_time_s).position_m;
  sample.command = task.command_at(time_s);
  sample.mode = mode;
  return sample;
}

}  // namespace handover
