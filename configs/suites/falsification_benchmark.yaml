# The falsification benchmark's properties (docs/properties.md, "Falsification benchmark"): the
# shipped controller and estimator bounds loosened until only a small corner of the benchmark
# campaign's fault box violates them, so that uniform random sampling needs many simulations.
# Each has a finite robustness (a margin in metres, in probability mass, in NEES), which the
# optimisers can descend; properties over mode signals have none (docs/properties.md).
name: bench
description: >
  WAM2 stays within 13 cm of its set point, the k kept mode trajectories carry at least 90 % of
  the posterior mass, and the averaged NEES stays below 60.
properties:
  - name: tracking_bound
    formula: always[0,60] tracking_error < 0.13
    description: controller.tracking_bound with 13 cm instead of 5 cm.
  - name: captured_mass
    formula: always[0,60] captured_mass >= 0.9
    description: estimator.captured_mass with 90 % instead of 99 %.
  - name: nees_bound
    formula: always[5,60] nees_average <= 60
    description: estimator.nees_not_overconfident with 60 instead of 7.75.
