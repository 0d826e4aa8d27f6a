# Fig. 14 of the paper as a campaign: 3 scenarios × 3 masses × 1000 trials on the endpoint plant.
# Run: handover campaign configs/campaigns/fig14.yaml -o out/fig14
kind: fig14
name: fig14
seed: 1
scenarios: [transfer, missed, stuck]
masses_kg: [0.550, 1.175, 2.050]
trials: 1000
estimator: kbest
k: 20
