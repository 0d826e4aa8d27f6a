# How weak may the hands' grip get before the hand-over fails? The Bullet plant's grip force
# range (configs/plant_bullet.yaml, randomisation.grip_force_N: [30, 80] N per pad, per hand)
# scaled per trial by a factor between 0.05 and 1: below μ F = m g / 2 the object slides out of
# WAM2's hand once WAM1 lets go (or out of WAM1's on the way). Failed trials' records say which
# failure and why (details.physical_failure); the worst one is shrunk toward full grip, to the
# weakest grip that still fails.
# Run: handover campaign configs/campaigns/bullet_weak_grip.yaml -o out/bullet_weak_grip
name: bullet-weak-grip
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
  plant_scale.randomisation.grip_force_N: {uniform: [0.05, 1.0], nominal: 1.0}
suites: []
trials: 100
confidence: 0.95
shrink: true
