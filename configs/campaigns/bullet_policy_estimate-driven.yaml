# The estimate-driven task executive on the Bullet contact plant (issue 17): the four scenarios, each
# failure from its physical cause (configs/plant_bullet.yaml, scenarios:) on top of the default
# randomisation, the object's mass drawn per trial. The summary gives each task outcome's rate
# (outcome.*), task.safe, task.aborts_a_stuck_transfer, task.delivers_a_good_transfer and
# physics.transferred with Clopper-Pearson intervals; the estimator in the loop uses the
# contact plant's model (configs/pha_model_bullet.yaml: the grasp offset as a mode-entry state).
# Compare with the other bullet_policy_*.yaml (docs/bullet_plant.md).
# Run: handover campaign configs/campaigns/bullet_policy_estimate-driven.yaml -o out/bullet_policy_estimate-driven
name: bullet-policy-estimate-driven
seed: 17
plant: bullet
plant_config: ../plant_bullet.yaml
task: ../task_bullet.yaml
model: ../pha_model_bullet.yaml
estimator: {name: kbest, k: 20}
policy: estimate-driven
scenarios: [transfer, missed, stuck, slipped]
parameters:
  object_mass_kg: {uniform: [0.55, 2.05]}
suites: []
trials: 200
confidence: 0.95
shrink: false
