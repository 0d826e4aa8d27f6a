# The real WAM2 through Barrett's libbarrett (plants/wam_driver; build with
# -DHANDOVER_WITH_LIBBARRETT=ON, run with handover-wam; docs/hardware.md).
# libbarrett's ProductManager file (CAN bus, WAM, hand). Leave empty for libbarrett's default,
# /etc/barrett/default.conf (or ~/.barrett/default.conf when that directory exists).
product_manager_config: ""
# The controller's model of WAM2: kinematics and base pose (the trace's world frame), masses
# (its gravity compensation replaces libbarrett's), torque limits. Calibrate the masses for the
# real arm; the controller file's model_mass_scale multiplies them (set it to 1.0 on hardware).
wam2: {file: arm_wam2.yaml}
controller_file: impedance_controller.yaml   # the same gains as the simulated arm
control_period_s: 0.002                      # libbarrett's execution manager: 500 Hz
sample_period_s: 0.1                         # trace rows, = the estimator's step
# Before the trial the arm moves (libbarrett's joint trajectory, gravity-compensated) to the
# joint angles of the task's first WAM2 set point, then the impedance controller takes over.
approach_velocity_rad_per_s: 0.5
approach_acceleration_rad_per_s2: 0.5
hand: true                 # send WAM2-OPEN / WAM2-CLOSE to the BarrettHand (false: no hand)
reading_timeout_s: 1.0     # no new reading for this long: the loop stopped (E-stop, idle)
