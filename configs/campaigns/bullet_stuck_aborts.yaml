# Issue 17's stuck acceptance on the Bullet contact plant: WAM1 fails to let go and the
# estimate-driven executive must abort (task.aborts_a_stuck_transfer); 100 trials, enough for a
# Clopper-Pearson 95 % lower bound above 0.95 when every trial passes (0.025^(1/100) = 0.964).
# Otherwise as configs/campaigns/bullet_policy_estimate-driven.yaml.
# Run: handover campaign configs/campaigns/bullet_stuck_aborts.yaml -o out/bullet_stuck_aborts
name: bullet-estimate-driven-stuck-only
seed: 29
plant: bullet
plant_config: ../plant_bullet.yaml
task: ../task_bullet.yaml
model: ../pha_model_bullet.yaml
estimator: {name: kbest, k: 20}
policy: estimate-driven
scenarios: [stuck]
parameters:
  object_mass_kg: {uniform: [0.55, 2.05]}
suites: []
trials: 100
confidence: 0.95
shrink: false
