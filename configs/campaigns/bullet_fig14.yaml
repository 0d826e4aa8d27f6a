# Fig. 14 of the paper on the Bullet contact plant: the percentage of 0.1 s steps at which the
# k-best MAP mode differs from the true mode, which here is read from the contacts (which hands
# press on the object), not from the task's outcome table. Each scenario's failure has its
# physical cause (configs/plant_bullet.yaml, scenarios:), on top of the default randomisation.
# A 60 s trial takes about 1 s, so the trial count is small.
# Run: handover campaign configs/campaigns/bullet_fig14.yaml -o out/bullet_fig14
kind: fig14
name: bullet_fig14
seed: 1
plant: bullet
plant_config: ../plant_bullet.yaml
task: ../task_bullet.yaml
model: ../pha_model_bullet.yaml
scenarios: [transfer, missed, stuck, slipped]
masses_kg: [0.550, 1.175, 2.050]
trials: 20
estimator: kbest
k: 20
# Every cell's MAP error at most 5 % of steps: met when the cell's Student-t interval of the mean
# lies at or below it (the twelve cells reach 3.27 % at most, docs/bullet_plant.md).
requirements:
  map_error_percent: {at_most: 5.0}
