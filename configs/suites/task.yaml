# Safety and liveness of the task executive on one run recorded by `handover simulate` (the
# trace carries `executive_phase`: 0 scripted, 1 waiting, 2 delivering, 3 aborting,
# 4 retreating). Check with: handover check configs/suites/task.yaml run.csv
name: task
description: >
  WAM2 never heads for the drop-off while WAM1 still holds the object, and the executive
  decides within the decision timeout after the pull-away.
properties:
  - name: never_delivers_a_shared_object
    formula: always[0,60] ((executive_phase > 1.5 and executive_phase < 2.5) implies mode != both)
    description: While WAM2 goes to the drop-off, the true mode is never both.
    needs: [true_mode]
  - name: decides_within_the_timeout
    formula: always[50.5,60] executive_phase > 1.5
    description: By 50.5 s (pull-away end 46 s, timeout 4 s, one step) a decision is taken.
