# The two-arm plant: both WAM4 arms, each under the impedance controller of the paper's
# Sec. 3.1 at 500 Hz, and the object as a point mass held by stiff grasp springs.
# Run it with configs/task_arm.yaml: the compact layout that keeps every joint torque within
# Barrett's limits with the 2.05 kg object (configs/task.yaml's layout saturates J2).
arms:
  wam1: {file: arm_wam1.yaml}
  wam2:
    file: arm_wam2.yaml
    base: {position_m: [0.8, 0.0, 0.0], yaw_deg: 180.0}   # compact layout: 0.8 m, facing WAM1
controller_file: impedance_controller.yaml   # gains and gravity-compensation error, both arms
control_period_s: 0.002                      # 500 Hz, torques held between ticks

# The grasp: a spring-damper (rest length zero) from the hand's tool point to the object, a
# point mass (its orientation is not modelled: nothing in the task turns it). An object no
# hand holds rests on a support: at first at the pick-up point, which it leaves when WAM1's
# grip pulls up with its weight; after the last hand lets go, where it was let go (the fall
# onto the drop-off table is not modelled; it does not act on either arm).
# With the 2.05 kg object: 49 rad/s, damping ratio 0.49; the hands sit within 4 mm of the
# object under its full weight.
grasp:
  stiffness_N_per_m: 5000.0
  damping_N_s_per_m: 100.0
  closing_time_s: 0.5                 # the grip builds up over this from the outcome instant

# Joint friction comes from the arm files; the gravity-compensation error from
# model_mass_scale in the controller file.
effects:
  coulomb_smoothing_rad_per_s: 0.01   # Coulomb friction F_c tanh(q̇ / this)
  encoder_offset_sigma_rad: 0.003     # per joint, once per trial: about 3 mm at the tool

encoder_noise:                        # at WAM2's endpoint, after the forward kinematics
  position_sigma_m: 0.001
  velocity_sigma_m_per_s: 0.01

# CVODE stops at every 2 ms tick anyway, and each tick's torque change costs it steps in
# proportion to how tight the tolerances are: over the 60 s transfer the tools stay within
# 0.2 mm of a 1e-8 run at these (30 400 steps, 1.1 RHS evaluations per tick); 1e-4 / 1e-6 gives
# 0.07 mm at 3.2× the work, 1e-6 / 1e-8 3 µm at 17× (tests/plants/arm/test_two_arm_plant.cpp).
integrator:
  method: bdf
  relative_tolerance: 1.0e-3
  absolute_tolerance: 1.0e-5          # rad, rad/s, m, m/s
  max_step_s: 0.0
# false: CVODE only stops at each control tick; true: it also restarts there (about 3× slower
# at these tolerances, the same trace to within them).
reset_at_control_ticks: false

sample_period_s: 0.1                  # observations, the estimator's step
