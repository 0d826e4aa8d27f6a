#pragma once
// What WAM2's sensors give the estimator, shared by the arm plants (two-arm CVODE, Bullet):
// encoder angles (the truth plus the trial's offset, in whole counts) and, through the forward
// kinematics, the endpoint position and velocity with the encoders' noise, beside the set points
// and the command of the trace schema.
#include "core/random.hpp"
#include "core/task.hpp"
#include "core/trace.hpp"
#include "plants/arm/arm_model.hpp"
#include "plants/endpoint/endpoint_plant.hpp"

namespace handover {

JointVector encoder_angles(const Wam4Parameters& arm, const JointVector& true_angles_rad,
                           const JointVector& offset_rad);

// The trace row at `time_s` (the sample's time; set points at `plant_time_s`, the plant's).
// Joint rates are taken as the WAM's velocity filter delivers them: exact.
TraceSample encoder_trace_sample(const ArmModel& wam2, const JointVector& measured_angles_rad,
                                 const JointVector& rates_rad_per_s, const EncoderNoise& noise,
                                 RandomStream& stream, const Task& task, double time_s,
                                 double plant_time_s, GraspMode mode);

}  // namespace handover
