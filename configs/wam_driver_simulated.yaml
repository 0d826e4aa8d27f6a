# The WAM driver on the simulated WAM (the default build; docs/hardware.md): configs/wam_driver.yaml
# with the simulated WAM as libbarrett's ProductManager file and WAM2's base where the simulated
# world has it. Run: handover-wam --config configs/wam_driver_simulated.yaml --task configs/task_arm.yaml
product_manager_config: simulated_wam.yaml
# The controller's model of WAM2: kinematics and base pose (the trace's world frame), masses
# (its gravity compensation replaces libbarrett's), torque limits. Calibrate the masses for the
# real arm; the controller file's model_mass_scale multiplies them (set it to 1.0 on hardware).
wam2:
  file: arm_wam2.yaml
  base: {position_m: [0.8, 0.0, 0.0], yaw_deg: 180.0}   # the simulated world's (plant_arm.yaml)
controller_file: impedance_controller.yaml   # the same gains as the simulated arm
control_period_s: 0.002                      # libbarrett's execution manager: 500 Hz
sample_period_s: 0.1                         # trace rows, = the estimator's step
# Before the trial the arm moves (libbarrett's joint trajectory, gravity-compensated) to the
# joint angles of the task's first WAM2 set point, then the impedance controller takes over.
approach_velocity_rad_per_s: 0.5
approach_acceleration_rad_per_s2: 0.5
hand: true                 # send WAM2-OPEN / WAM2-CLOSE to the BarrettHand (false: no hand)
reading_timeout_s: 1.0     # no new reading for this long: the loop stopped (E-stop, idle)
