# Properties of WAM2's grasp-state estimator on one 60 s hand-over run (configs/task.yaml).
# Check with: handover check configs/suites/estimator.yaml run.csv est.csv
# Windows start where the past operators they contain have a full window, so the first seconds
# of a trace are not judged on a truncated history.
name: estimator
description: >
  The MAP mode settles to the true grasp mode within 1.5 s of each true transition and stays
  there; it raises no false alarm lasting 1 s; the kept hypotheses capture at least 99 % of the
  probability mass; the continuous estimate's NEES against the plant's true state stays below
  its upper chi-square bound (the estimate is not overconfident).
properties:
  - name: map_settles_to_empty
    formula: always[1.5,60] ((historically[0,1.5] (mode == empty)) implies map_mode == empty)
    description: Once WAM2 has been empty for 1.5 s, the MAP mode is empty.
    needs: [true_mode]
  - name: map_settles_to_WAM2
    formula: always[1.5,60] ((historically[0,1.5] (mode == WAM2)) implies map_mode == WAM2)
    description: Once WAM2 alone has held the object for 1.5 s, the MAP mode is WAM2.
    needs: [true_mode]
  - name: map_settles_to_both
    formula: always[1.5,60] ((historically[0,1.5] (mode == both)) implies map_mode == both)
    description: Once both hands have held the object for 1.5 s, the MAP mode is both.
    needs: [true_mode]
  # A false alarm is a MAP mode the true mode has not had in the last 1.5 s (a MAP mode that
  # lags a true transition is late, which the settling properties judge, not false).
  - name: no_false_empty_alarm
    formula: always[2.5,60] (not historically[0,1] (map_mode == empty and not once[0,1.5] (mode == empty)))
    description: The MAP mode never claims for 1 s that WAM2 is empty when it has not been.
    needs: [true_mode]
  - name: no_false_WAM2_alarm
    formula: always[2.5,60] (not historically[0,1] (map_mode == WAM2 and not once[0,1.5] (mode == WAM2)))
    description: The MAP mode never claims for 1 s that WAM2 alone holds the object when it has not.
    needs: [true_mode]
  - name: no_false_both_alarm
    formula: always[2.5,60] (not historically[0,1] (map_mode == both and not once[0,1.5] (mode == both)))
    description: The MAP mode never claims for 1 s that both hands hold the object when they have not.
    needs: [true_mode]
  - name: captured_mass
    formula: always[0,60] captured_mass >= 0.99
    description: The k kept mode trajectories carry at least 99 % of the posterior mass.
  # The estimate against the plant's true state (plants that know it: endpoint, arm). NEES has
  # 6 degrees of freedom per step; its 5 s mean (50 steps) stays below χ²(300; 0.9995) / 50 =
  # 7.75 with probability 0.999 per window for a consistent estimator (treating the 50 steps as
  # independent, which they are not: the bound is approximate). Only the overconfident side is
  # required here: a cautious estimator is inefficient, an overconfident one is unsafe. The
  # two-sided test is configs/suites/consistency.yaml. Not applicable without the true state.
  - name: nees_not_overconfident
    formula: always[5,60] nees_average <= 7.75
    description: The estimate's NEES, averaged over 5 s, stays below the upper bound of its 99.9 % chi-square interval.
