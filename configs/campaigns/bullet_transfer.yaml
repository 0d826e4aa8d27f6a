# The scripted transfer on the Bullet contact plant: every failure comes from physics (the
# default randomisation of configs/plant_bullet.yaml: initialisation error, friction, grip
# force, mass), none from a scripted outcome; the transfer success rate with its
# Clopper-Pearson interval. The campaign runner does not choose plants by name yet (it runs the
# endpoint plant); until it does, the same 200 trials run as the slow test
# BulletTransfer.DISABLED_SucceedsInAtLeast95PercentOf200SeededTrials (docs/bullet_plant.md:
# 150 of 200 today, short of the paper's 95 %).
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
