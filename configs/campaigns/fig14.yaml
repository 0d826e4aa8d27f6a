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
# Every cell's MAP error at most 15 % of steps: met when the cell's Student-t interval of the mean
# lies at or below it. A guard against regressions, not the paper's figure: the hardest cell,
# transfer at 0.55 kg, reaches 13.11 % (docs/fig14.md).
requirements:
  map_error_percent: {at_most: 15.0}
