# The campaign of glitch_while_carrying.yaml with the glitch in one run of five hundred instead
# of one of five: the failure needs a glitch, so its probability is a hundredth of that
# campaign's, about 1e-4, out of reach of plain Monte Carlo (an interval of ±50 % would take some
# 150 000 runs). Run:
#   handover campaign configs/campaigns/glitch_while_carrying_rare.yaml --rare-event controller.carrying_tracking_settles -o out
name: glitch-while-carrying-rare
seed: 32
plant: endpoint
plant_config: ../plant_endpoint.yaml
task: ../task.yaml
model: ../pha_model.yaml
estimator: {name: kbest, k: 20}
policy: estimate-driven
scenarios: [transfer, missed, stuck, slipped]
parameters:
  object_mass_kg: {uniform: [0.55, 1.2]}
  fault.glitch_time_s: {uniform: [0.0, 60.0]}
  fault.glitch_magnitude_m: {probability: 0.002, value: {uniform: [0.0, 0.1]}, nominal: 0.0}
suites: [../suites/controller.yaml]
trials: 1000
confidence: 0.95
shrink: false
rare_event: {samples_per_stage: 1000, final_samples: 2000}
