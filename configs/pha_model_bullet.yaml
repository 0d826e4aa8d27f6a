# WAM2's grasp-mode model for the Bullet contact plant (configs/plant_bullet.yaml): the paper's
# automaton (configs/pha_model.yaml: eqs. 4-6 with the docs/model.md errata, Table 1) with the grasp
# as a mode-entry state. On the contact plant WAM2 closes on an object WAM1 already carries at
# its sagged height and the rigid grasp keeps that load sharing: there is no sag jump at the
# grasp (docs/bullet_plant.md). So on entry to `both` the offset d between WAM2's endpoint and
# WAM1's grip becomes a state, reset to where WAM1 carrying the object alone would hold it,
# and `both` is recognised by its coupling (mass, stiffness, WAM1's pull when the set points
# separate) instead of a sag jump. The endpoint and arm plants attach the object at one point
# (the paper's eq. 6), so they keep configs/pha_model.yaml; `--plant bullet` chooses this file.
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
  # The constant part of the unmodelled effects is a state here (bias_force_state below: the
  # per-trial encoder offsets of about 1 cm at the tool act through the 500 N/m impedance like
  # a constant force of a few N, and gravity-compensation errors), so the process noise only
  # covers what varies (friction, contact). It is a force (N^2 s), which each mode's mass turns
  # into an acceleration (q / M^2: 3 kg empty, 3 kg + object holding, 6 kg + object in both),
  # 0.045 N^2 s being configs/pha_model.yaml's 0.05 m^2/s^3 / 10 at WAM2's bare 3 kg. One
  # acceleration density for every mode instead would spread the heavier `both`'s prediction
  # more and count quiet data against it (docs/bullet_plant.md).
  process_force_density_N2_s: 0.045
  observation_noise:
    position_sigma_m: 0.006
    velocity_sigma_m_per_s: 0.02
  initial_state:            # broad prior, conditioned on the first observation
    position_sigma_m: 1.0
    velocity_sigma_m_per_s: 1.0
  # On entry to `both` (from empty or WAM2): d = x - x_d1 + (m_obj g / K_P1) e_z + N(0, sigma^2)
  # per axis: WAM1's grip at its sagged equilibrium. sigma covers WAM1's own gravity-compensation
  # error, joint friction and both arms' encoder offsets (about 1 cm at the tool).
  grasp_offset:
    prior: wam1_grip
    sigma_m: 0.01
  # A constant force on WAM2's endpoint per axis, N(0, 3 N^2) per trial, learned from the data.
  bias_force_state:
    sigma_N: 3.0

# Table 1: per command, from each mode the probabilities of [empty, WAM2, both].
transitions:
  WAM1-OPEN:  {empty: [1.0, 0.0, 0.0], WAM2: [0.0, 1.0, 0.0], both: [0.1, 0.1, 0.8]}
  WAM1-CLOSE: {empty: [1.0, 0.0, 0.0], WAM2: [0.1, 0.8, 0.1], both: [0.0, 0.0, 1.0]}
  WAM2-OPEN:  {empty: [1.0, 0.0, 0.0], WAM2: [1.0, 0.0, 0.0], both: [1.0, 0.0, 0.0]}
  WAM2-CLOSE: {empty: [0.8, 0.1, 0.1], WAM2: [0.0, 1.0, 0.0], both: [0.0, 0.0, 1.0]}
  # Steps without a command keep the mode, except that an object WAM2 holds alone may slip out
  # at any step (0.1 % per step): on contact physics a slip needs no command (a probe can shake
  # loose a grip at its limit), and without this entry no step outside a command window could
  # reach `empty` from `WAM2` (docs/bullet_plant.md).
  no_command: {WAM2: [0.001, 0.999, 0.0]}

initial_mode_probabilities: {empty: 1.0}   # the task starts with WAM2's hand empty
