# The scripted transfer on the Bullet contact plant: every failure comes from physics (the
# default randomisation of configs/plant_bullet.yaml: initialisation error, friction, grip
# force, mass), none from a scripted outcome. The summary's physics.transferred is the transfer
# success rate with its Clopper-Pearson interval; a failed trial's record says which failure
# and why (details.physical_failure). The estimator runs in the loop: each record's
# map_error_percent is the Fig. 14 quantity of that trial (docs/bullet_plant.md).
# Run: handover campaign configs/campaigns/bullet_transfer.yaml -o out/bullet_transfer
name: bullet-transfer
seed: 2026
plant: bullet
plant_config: ../plant_bullet.yaml
task: ../task_bullet.yaml
model: ../pha_model.yaml
estimator: {name: kbest, k: 20}
policy: scripted
scenarios: [transfer]
parameters:
  object_mass_kg: {choice: [2.05]}
suites: []
trials: 200
confidence: 0.95
shrink: false
