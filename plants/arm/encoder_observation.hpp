#pragma once
// What WAM2's sensors give the estimator, shared by the arm plants (two-arm CVODE, Bullet):
// encoder angles (the truth plus the trial's offset, in whole counts) and, through the forward
// kinematics, the endpoint position and velocity with the encoders' noise, beside the set points
// and the command of the trace schema.
#include "core/random.hpp"
#include "core/task.hpp"
#include "core/trace.hpp"
#include "plants/encoder_noise.hpp"
#include "plants/plant.hpp"
#include "robot/arm_model.hpp"

namespace handover {

// One control tick of an arm: what its encoders read and the torques its controller commanded.
struct WamReading {
  double time_s = 0.0;
  JointVector joint_angles_rad = JointVector::Zero();
  JointVector joint_rates_rad_per_s = JointVector::Zero();
  JointTorques torques_N_m = JointTorques::Zero();
};

// Extra columns of a WAM2 recording: q2_1..q2_4 (rad), tau2_1..tau2_4 (N·m).
std::vector<std::string> wam2_reading_columns();

// WAM2's trace sample from a reading: the endpoint and its velocity through `wam2`'s forward
// kinematics and position Jacobian (world frame), both set points and the hand command from
// the task at the reading's time, no true mode (a real arm has none), and the reading's joint
// angles and torques as the extras of wam2_reading_columns().
PlantSample wam2_sample(const ArmModel& wam2, const Plan& plan, const WamReading& reading);

JointVector encoder_angles(const Wam4Parameters& arm, const JointVector& true_angles_rad,
                           const JointVector& offset_rad);

// The trace row at `time_s` (the sample's time; set points at `plant_time_s`, the plant's).
// Joint rates are taken as the WAM's velocity filter delivers them: exact.
TraceSample encoder_trace_sample(const ArmModel& wam2, const JointVector& measured_angles_rad,
                                 const JointVector& rates_rad_per_s, const EncoderNoise& noise,
                                 RandomStream& stream, const Plan& plan, double time_s,
                                 double plant_time_s, GraspMode mode);

}  // namespace handover
