# The falsification benchmark (docs/properties.md, "Falsification benchmark"): the default
# campaign's faults, each drawn over its whole range (no probability of being off), on the
# transfer scenario, against loosened bounds (configs/suites/falsification_benchmark.yaml) that
# only a small corner of this box violates. Compare the optimisers with:
# scripts/falsification_benchmark.py build/bin/handover configs/campaigns/falsification_benchmark.yaml bench.tracking_bound,bench.captured_mass,bench.nees_bound
name: falsification-benchmark
seed: 1
plant: endpoint
plant_config: ../plant_endpoint.yaml
task: ../task.yaml
model: ../pha_model.yaml
estimator: {name: kbest, k: 20}
policy: estimate-driven
scenarios: [transfer]
parameters:
  object_mass_kg: {uniform: [0.55, 2.05]}
  plant_scale.impedance.wam2_mass_kg: {uniform: [0.8, 1.2], nominal: 1.0}
  plant_scale.impedance.wam2_stiffness_N_per_m: {uniform: [0.9, 1.1], nominal: 1.0}
  plant.unmodelled_effects.gravity_compensation_bias_sigma_N: {uniform: [1.0, 3.0], nominal: 0.0}
  plant.unmodelled_effects.coulomb_friction_N: {uniform: [0.5, 1.5], nominal: 0.0}
  fault.dropout_start_s: {uniform: [30.0, 50.0]}
  fault.dropout_duration_s: {uniform: [0.2, 1.5], nominal: 0.0}
  fault.glitch_time_s: {uniform: [20.0, 58.0]}
  fault.glitch_magnitude_m: {uniform: [0.01, 0.05], nominal: 0.0}
  fault.command_delay_s: {uniform: [0.1, 0.5], nominal: 0.0}
  plant_scale.encoder_noise: {uniform: [1.0, 2.0], nominal: 1.0}
suites: [../suites/falsification_benchmark.yaml]
trials: 400
confidence: 0.95
shrink: false
