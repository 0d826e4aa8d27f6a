# A failure of about one run in a hundred, for comparing the rare-event estimate with plain
# Monte Carlo: an encoder glitch (in one run of five) large enough, while WAM2 carries the object
# alone, pushes its measured position more than 5 cm from its set point
# (controller.carrying_tracking_settles). The objects are light enough (at most 1.2 kg) that no
# run fails without a glitch. glitch_while_carrying_rare.yaml is this campaign with a glitch in
# one run of five hundred. Run:
#   handover campaign configs/campaigns/glitch_while_carrying.yaml -o out              (plain)
#   handover campaign configs/campaigns/glitch_while_carrying.yaml --rare-event controller.carrying_tracking_settles -o out
name: glitch-while-carrying
seed: 31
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
  fault.glitch_magnitude_m: {probability: 0.2, value: {uniform: [0.0, 0.1]}, nominal: 0.0}
suites: [../suites/controller.yaml]
trials: 20000
confidence: 0.95
shrink: false
rare_event: {samples_per_stage: 1000, final_samples: 2000}
