# Fig. 14 of the paper on the two-arm plant (two WAM4 arms under impedance control, the object a
# point mass in the grasp springs), in the compact layout of configs/task_arm.yaml. A 60 s trial
# takes about 0.4 s here (the endpoint plant's take a few ms), so the trial count is small.
# Run: handover campaign configs/campaigns/arm_fig14.yaml -o out/arm_fig14
kind: fig14
name: arm_fig14
seed: 1
plant: arm
plant_config: ../plant_arm.yaml
task: ../task_arm.yaml
model: ../pha_model.yaml
scenarios: [transfer, missed, stuck]
masses_kg: [0.550, 1.175, 2.050]
trials: 10
estimator: kbest
k: 20
