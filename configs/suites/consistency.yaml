# Statistical consistency of WAM2's continuous estimate against the plant's true state: the
# two-sided NEES test (Bar-Shalom). Check with:
#   handover check configs/suites/consistency.yaml run.csv
# NEES has 6 degrees of freedom per step; its mean over 5 s (50 steps, 300 degrees of freedom)
# lies in [χ²(300; 0.0005), χ²(300; 0.9995)] / 50 = [4.52, 7.75] with probability 0.999 for a
# consistent estimator (treating the 50 steps as independent, which they are not: the interval is
# approximate). The shipped model is deliberately conservative, so its NEES is below the interval
# on the shipped plants and this suite fails there; it is not part of the default campaign.
name: consistency
description: >
  The continuous estimate's NEES against the plant's true state stays within its two-sided
  chi-square interval: neither overconfident nor too cautious.
properties:
  - name: nees_consistent
    formula: always[5,60] (nees_average >= 4.52 and nees_average <= 7.75)
    description: The estimate's NEES, averaged over 5 s, stays inside its two-sided 99.9 % chi-square interval.
