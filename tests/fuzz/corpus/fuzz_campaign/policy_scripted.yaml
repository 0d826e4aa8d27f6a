# The scripted task executive over the four scenarios with randomised faults (issue "the task
# decides on the estimate"): the rate of each task outcome with its Clopper-Pearson interval.
# Compare with the other policy_*.yaml. Run: handover campaign configs/campaigns/policy_scripted.yaml -o out/scripted
name: policy-scripted
seed: 11
plant: endpoint
plant_config: ../plant_endpoint.yaml
task: ../task.yaml
model: ../pha_model.yaml
estimator: {name: kbest, k: 20}
policy: scripted
scenarios: [transfer, missed, stuck, slipped]
parameters:
  object_mass_kg: {uniform: [0.55, 2.05]}
  plant_scale.impedance.wam2_mass_kg: {uniform: [0.8, 1.2], nominal: 1.0}
  plant.unmodelled_effects.gravity_compensation_bias_sigma_N: {uniform: [1.0, 3.0], nominal: 0.0}
  fault.dropout_start_s: {uniform: [30.0, 50.0]}
  fault.dropout_duration_s: {probability: 0.2, value: {uniform: [0.2, 1.5]}, nominal: 0.0}
  fault.glitch_time_s: {uniform: [20.0, 58.0]}
  fault.glitch_magnitude_m: {probability: 0.2, value: {uniform: [0.01, 0.05]}, nominal: 0.0}
suites: []
trials: 400
confidence: 0.95
shrink: false
