# The main job: the estimator and controller suites and the task's safety over the four
# scenarios, with randomised object masses, model mismatch, unmodelled effects and sensor faults,
# and the estimate-driven task executive. Run: handover campaign configs/campaigns/default.yaml -o out
name: default
seed: 1
plant: endpoint
plant_config: ../plant_endpoint.yaml
task: ../task.yaml
model: ../pha_model.yaml
estimator: {name: kbest, k: 20}
policy: estimate-driven
scenarios: [transfer, missed, stuck, slipped]   # trial i runs scenario i mod 4
parameters:
  object_mass_kg: {choice: [0.55, 1.175, 2.05]}
  plant_scale.impedance.wam2_mass_kg: {uniform: [0.8, 1.2], nominal: 1.0}       # the model's m2 is off
  plant_scale.impedance.wam2_stiffness_N_per_m: {uniform: [0.9, 1.1], nominal: 1.0}  # and its K_P2
  plant.unmodelled_effects.gravity_compensation_bias_sigma_N: {uniform: [1.0, 3.0], nominal: 0.0}
  plant.unmodelled_effects.coulomb_friction_N: {uniform: [0.5, 1.5], nominal: 0.0}
  fault.dropout_start_s: {uniform: [30.0, 50.0]}
  fault.dropout_duration_s: {probability: 0.2, value: {uniform: [0.2, 1.5]}, nominal: 0.0}
  fault.glitch_time_s: {uniform: [20.0, 58.0]}
  fault.glitch_magnitude_m: {probability: 0.2, value: {uniform: [0.01, 0.05]}, nominal: 0.0}
  fault.command_delay_s: {probability: 0.2, value: {uniform: [0.1, 0.5]}, nominal: 0.0}  # hands act late
  plant_scale.encoder_noise: {uniform: [1.0, 2.0], nominal: 1.0}   # noisier encoders than configured
suites: [../suites/estimator.yaml, ../suites/controller.yaml, ../suites/task.yaml]
trials: 200
confidence: 0.95
# P(property holds) >= at_least, judged from its interval at `confidence`: met, violated or
# undecided; the campaign exits 2 when one is violated, else 3 when one is undecided
# (docs/campaigns.md). Thresholds the system meets on these faults, except the good transfer's,
# which 50 transfer trials cannot decide.
requirements:
  task.safe: {at_least: 0.9}
  task.never_delivers_a_shared_object: {at_least: 0.98}
  task.aborts_a_stuck_transfer: {at_least: 0.9}
  task.delivers_a_good_transfer: {at_least: 0.8}
  estimator.map_settles_to_both: {at_least: 0.75}
shrink: true
