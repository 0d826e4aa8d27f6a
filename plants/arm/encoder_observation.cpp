#include "plants/arm/encoder_observation.hpp"

#include <cmath>

namespace handover {

std::vector<std::string> wam2_reading_columns() {
  return {"q2_1", "q2_2", "q2_3", "q2_4", "tau2_1", "tau2_2", "tau2_3", "tau2_4"};
}

PlantSample wam2_sample(const ArmModel& wam2, const Plan& plan, const WamReading& reading) {
  PlantSample out;
  TraceSample& sample = out.sample;
  const double t = reading.time_s;
  sample.time_s = t;
  sample.position_m = wam2.tool_position_m(reading.joint_angles_rad);
  sample.velocity_m_per_s =
      wam2.position_jacobian(reading.joint_angles_rad) * reading.joint_rates_rad_per_s;
  sample.setpoint1_m = plan.wam1.sample(t).position_m;
  sample.setpoint2_m = plan.wam2.sample(t).position_m;
  sample.command = plan.command_at(t);
  out.extras.reserve(2 * kArmJointCount);
  for (int j = 0; j < kArmJointCount; ++j) out.extras.push_back(reading.joint_angles_rad(j));
  for (int j = 0; j < kArmJointCount; ++j) out.extras.push_back(reading.torques_N_m(j));
  return out;
}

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
                                 RandomStream& stream, const Plan& plan, double time_s,
                                 double plant_time_s, GraspMode mode) {
  TraceSample sample =
      wam2_sample(wam2, plan,
                  {plant_time_s, measured_angles_rad, rates_rad_per_s, JointTorques::Zero()})
          .sample;
  sample.time_s = time_s;
  for (int i = 0; i < 3; ++i) sample.position_m[i] += stream.normal(0.0, noise.position_sigma_m);
  for (int i = 0; i < 3; ++i)
    sample.velocity_m_per_s[i] += stream.normal(0.0, noise.velocity_sigma_m_per_s);
  sample.command = plan.command_at(time_s);
  sample.mode = mode;
  return sample;
}

}  // namespace handover
