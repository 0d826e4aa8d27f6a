# Fig. 14 of the paper on the Bullet contact plant: the percentage of 0.1 s steps at which the
# k-best MAP mode differs from the true mode, which here is read from the contacts (which hands
# press on the object), not from the task's outcome table. Each scenario's failure has its
# physical cause (configs/plant_bullet.yaml, scenarios:), on top of the default randomisation.
# 100 trials per cell (1200 trials): the intervals of bullet_fig14.yaml (20 per cell) about
# 2.2 times narrower; about 10 minutes on 2 cores (docs/speed.md).
# Run: handover campaign configs/campaigns/bullet_fig14_100.yaml -o out/bullet_fig14_100
kind: fig14
name: bullet_fig14_100
seed: 1
plant: bullet
plant_config: ../plant_bullet.yaml
task: ../task_bullet.yaml
model: ../pha_model_bullet.yaml
scenarios: [transfer, missed, stuck, slipped]
masses_kg: [0.550, 1.175, 2.050]
trials: 100
estimator: kbest
k: 20
