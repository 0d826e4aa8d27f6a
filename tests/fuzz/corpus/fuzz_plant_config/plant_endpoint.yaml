# The endpoint plant: WAM2's endpoint under eqs. 4-6 (docs/model.md defaults), integrated with CVODE,
# with the unmodelled effects that make the paper's steady-state errors of a few centimetres.
impedance:
  wam1_mass_kg: 3.0                        # m1, effective endpoint mass
  wam2_mass_kg: 3.0                        # m2
  wam1_stiffness_N_per_m: [500, 500, 500]  # K_P1 per axis
  wam2_stiffness_N_per_m: [500, 500, 500]  # K_P2
  wam1_damping_N_s_per_m: [50, 50, 50]     # K_D1: damping ratio about 0.65 in mode empty
  wam2_damping_N_s_per_m: [50, 50, 50]     # K_D2
  gravity_m_per_s2: 9.81

unmodelled_effects:
  gravity_compensation_bias_sigma_N: 2.0   # bias force per axis, N(0, σ²), once per trial
  coulomb_friction_N: 1.0                  # per axis
  coulomb_smoothing_velocity_m_per_s: 0.005  # tanh smoothing of the friction's sign
  encoder_offset_sigma_m: 0.003            # encoder initialisation offset per axis, per trial

encoder_noise:
  position_sigma_m: 0.001
  velocity_sigma_m_per_s: 0.01             # velocity by differencing

integrator:
  method: bdf                              # bdf or adams
  relative_tolerance: 1.0e-6
  absolute_tolerance: 1.0e-9
  max_step_s: 0.0                          # 0: CVODE chooses

sample_period_s: 0.1                       # observations, the estimator's step
