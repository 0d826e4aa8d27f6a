# The Bullet contact plant: both WAM4 arms as Bullet 3 multibodies (double precision) under
# the impedance controller of the two-arm plant, two-pad hands, and the object a rigid box held
# only by the pads' friction. WAM2's true grasp mode is read from the contacts.
# Run it with configs/task_arm.yaml (the compact layout of the arm plant).
arm_plant_file: plant_arm.yaml   # arms, controller and its 500 Hz, encoder noise, sample period
                                 # (its grasp springs, effects and integrator are not used here)
physics:
  time_step_s: 0.002             # one Bullet step; must divide the 2 ms control period
  solver_iterations: 10          # at most; fixed, so the same seed gives the same trace
  solver_residual_threshold: 1.0e-8   # stop iterating once converged (0: always all of them)

# Each hand: two pads across the tool plate's y axis (horizontal at q3 = 0), centred on the
# tool point the set points name. Each pad is position-controlled with a force limit: its
# target travels from open to shut over closing_time_s and on past the object, so a pad on the
# object pushes with its force limit, the trial's grip force (randomisation below).
hands:
  grasp_center_in_tool_m: [0.0, 0.0, 0.0]
  pad_half_extents_m: [0.02, 0.005, 0.025]   # along the tool's x, y (thickness), z: inside the object's face
  pad_mass_kg: 0.1                           # each; taken out of the arm file's hand payload
  torsional_friction_radius_m: 0.013        # friction torque ≤ μ · this · N: 2/3 of a 2 cm disc
  open_gap_m: 0.16                           # between the pads' faces, open (12 cm: the open pad clipped the object on the approach)
  closing_time_s: 0.5
  # The parallel gripper's linkage, a spring-damper on the pads' common displacement (at most
  # the grip force): it centres the object between the pads and holds it there. Without it a
  # held object sits in neutral balance between two pads pushing at their force limits and
  # drifts along the pad axis (3 cm within seconds), and WAM2's pads then miss or clip it.
  centring_stiffness_N_per_m: 2000.0         # 2 kg off a level pad axis by 5 degrees: 0.9 mm
  centring_damping_N_s_per_m: 40.0

# The object: a box of the trial's mass (× the mass scale below). Bullet multiplies the two
# surfaces' coefficients; the object's own is 1, so the pads' and supports' are the pairs'.
object:
  half_extents_m: [0.03, 0.03, 0.05]   # 6 cm between the pads, 10 cm tall
  support_friction: 0.5                # on its table at the pick-up point and on the floor

# A hand carries the object when its pads press on it with more than the threshold; a change
# is the mode once it has held for debounce_s.
contact_mode:
  normal_force_threshold_N: 2.0
  debounce_s: 0.1

# Drawn per trial (from the trial's plant-parameter stream).
randomisation:
  encoder_offset_sigma_rad: 0.010  # both arms, each joint: the initialisation error (about 1 cm at the tool)
  friction: [0.6, 1.0]             # pad-object μ, uniform, per hand
  grip_force_N: [30.0, 80.0]       # each pad's force limit, uniform, per hand
  mass_scale: [0.95, 1.05]         # × the trial's object mass, uniform

# The physical cause given to each failure scenario of the task file (on top of the above);
# the transfer has none. Holding limit of WAM2 alone: μ · F_grip ≥ m g / 2.
scenarios:
  transfer: {}
  missed:                          # WAM2's encoders initialised off: its hand closes beside
    wam2_encoder_offset_rad: [0.0, 0.0, 0.0, 0.15]   # the object (about 5 cm)
  stuck:
    wam1_stuck_closed: true        # WAM1's finger actuator does not open on WAM1-OPEN
  slipped:
    wam2_grip_force_N: 4.0         # μ · 4 N ≤ 4 N < m g / 2 ≈ 10 N: WAM2 cannot carry it alone
