# Properties of WAM2's impedance controller on one 60 s hand-over run (configs/task.yaml):
# tracking_error = |pos - xd2| in metres. Check with: handover check configs/suites/controller.yaml run.csv
# Carrying the object, the impedance controller sags under its weight by a few centimetres, so
# the bounds depend on what WAM2 holds; transients after each change of grasp are excluded.
name: controller
description: >
  WAM2 tracks its set point within 2 cm empty-handed, within 5 cm once it has carried the
  object alone for 1.5 s, and never strays more than 5 cm from it during the run.
properties:
  - name: free_motion_tracking
    formula: always[0,30] tracking_error < 0.02
    description: Before the hand-over, moving empty-handed, WAM2 stays within 2 cm of its set point.
  - name: empty_tracking_settles
    formula: always[2,60] ((historically[0,2] (mode == empty)) implies tracking_error < 0.02)
    description: Once WAM2 has been empty-handed for 2 s (also after letting go), it is within 2 cm.
    needs: [true_mode]
  - name: carrying_tracking_settles
    formula: always[1.5,60] ((historically[0,1.5] (mode == WAM2)) implies tracking_error < 0.05)
    description: Once WAM2 has carried the object alone for 1.5 s, it is within 5 cm of its set point.
    needs: [true_mode]
  - name: tracking_bound
    formula: always[0,60] tracking_error < 0.05
    description: WAM2 is never more than 5 cm from its set point, transients included.
