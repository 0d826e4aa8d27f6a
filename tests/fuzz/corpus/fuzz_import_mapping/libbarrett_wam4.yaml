# WAM2's libbarrett log (systems::PeriodicDataLogger + log::Reader::exportCSV) as a trace:
# no header, one row per logged sample with the fields of the logging tuple
#   1 time (s) | 2-5 joint positions (rad) | 6-9 joint velocities (rad/s) | 10-13 joint torques
#   (N·m) | 14-16 tool position (m, base frame) | 17-20 tool orientation quaternion w, x, y, z.
# The endpoint comes from the joint angles through WAM2's forward kinematics in the world frame
# (configs/arm_wam2.yaml), its velocity from the joint velocities through the Jacobian. The log
# has no set points or hand commands: give the task file the run executed (handover import
# --task), whose time 0 is the first logged sample.
source:
  header: false
time:
  column: 1
  scale: 1.0            # libbarrett logs seconds
  start_at_zero: true   # the logger's clock starts when the program does, not with the task
resample_period_s: 0.1  # the estimator's step
joint_angles:
  columns: [2, 3, 4, 5]
  velocity_columns: [6, 7, 8, 9]
  scale: 1.0            # rad (use 0.017453292519943295 for a log in degrees)
  arm: ../arm_wam2.yaml
extras:                 # kept beside the standard columns, for plots and checks
  torque_1_N_m: {column: 10}
  torque_2_N_m: {column: 11}
  torque_3_N_m: {column: 12}
  torque_4_N_m: {column: 13}
