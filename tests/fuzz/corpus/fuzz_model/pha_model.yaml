# WAM2's grasp-mode model: the probabilistic hybrid automaton of the paper's Sec. 4
# (eqs. 4-6 with the docs/model.md errata, Table 1), as the estimator believes it.
step_s: 0.1                 # the paper's estimator step
command_window_steps: 10    # a hand command is issued over about 1 s
modes: [empty, WAM2, both]
commands: [WAM1-OPEN, WAM1-CLOSE, WAM2-OPEN, WAM2-CLOSE]

dynamics:
  type: impedance           # eqs. 4-6 per axis, state [x, y, z, vx, vy, vz]
  object_mass_kg: 2.05      # overridden by --mass
  impedance:
    wam1_mass_kg: 3.0
    wam2_mass_kg: 3.0
    wam1_stiffness_N_per_m: [500, 500, 500]
    wam2_stiffness_N_per_m: [500, 500, 500]
    wam1_damping_N_s_per_m: [50, 50, 50]
    wam2_damping_N_s_per_m: [50, 50, 50]
    gravity_m_per_s2: 9.81
  # Tuning, not physics: the noise must cover the plant's unmodelled effects (a per-trial bias
  # force of about 2 N, about 1 N of friction, a 3 mm encoder offset) as well as the encoders.
  process_acceleration_density_m2_per_s3: 0.05
  observation_noise:
    position_sigma_m: 0.006
    velocity_sigma_m_per_s: 0.02
  initial_state:            # broad prior, conditioned on the first observation
    position_sigma_m: 1.0
    velocity_sigma_m_per_s: 1.0

# Table 1: per command, from each mode the probabilities of [empty, WAM2, both].
transitions:
  WAM1-OPEN:  {empty: [1.0, 0.0, 0.0], WAM2: [0.0, 1.0, 0.0], both: [0.1, 0.1, 0.8]}
  WAM1-CLOSE: {empty: [1.0, 0.0, 0.0], WAM2: [0.1, 0.8, 0.1], both: [0.0, 0.0, 1.0]}
  WAM2-OPEN:  {empty: [1.0, 0.0, 0.0], WAM2: [1.0, 0.0, 0.0], both: [1.0, 0.0, 0.0]}
  WAM2-CLOSE: {empty: [0.8, 0.1, 0.1], WAM2: [0.0, 1.0, 0.0], both: [0.0, 0.0, 1.0]}
  # no_command: steps without a command keep the mode (identity) unless given here.

initial_mode_probabilities: {empty: 1.0}   # the task starts with WAM2's hand empty
