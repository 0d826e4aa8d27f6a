# The hand-over task of the paper's Sec. 5 (docs/model.md, "default timeline").
# World frame: z up, WAM1's base at the origin, WAM2's base 1.0 m along +x facing WAM1.
# Positions in metres, times in seconds, q3 (elbow twist) in radians.
duration_s: 60.0
initial_mode: empty

wam1:                     # the giver
  waypoints:
    - {time_s: 0.0,  position_m: [0.35, 0.00, 0.40], q3_rad: 0.0}
    - {time_s: 9.0,  position_m: [0.45, -0.35, 0.10], q3_rad: 0.0}   # pick-up point
    - {time_s: 11.0, position_m: [0.45, -0.35, 0.10], q3_rad: 0.0}   # WAM1-CLOSE about 10 s
    - {time_s: 25.0, position_m: [0.50, 0.00, 0.40], q3_rad: 0.0}    # hand-over point
    - {time_s: 47.0, position_m: [0.50, 0.00, 0.40], q3_rad: 0.0}
    - {time_s: 55.0, position_m: [0.35, 0.00, 0.45], q3_rad: 0.0}    # back away

wam2:                     # the recipient, whose grasp mode is estimated
  waypoints:
    - {time_s: 0.0,  position_m: [0.65, 0.00, 0.40], q3_rad: 0.0}
    - {time_s: 15.0, position_m: [0.65, 0.00, 0.40], q3_rad: 0.0}
    - {time_s: 33.0, position_m: [0.51, 0.00, 0.40], q3_rad: 0.0}    # 1 cm off WAM1's set point
    - {time_s: 38.0, position_m: [0.51, 0.00, 0.40], q3_rad: 0.0}
    - {time_s: 46.0, position_m: [0.61, 0.00, 0.40], q3_rad: 0.0}    # pull-away: 10 cm
    - {time_s: 54.0, position_m: [0.60, 0.35, 0.15], q3_rad: 0.0}    # drop-off point

# Each command is issued over its window; the hand takes about 0.5 s, so the physical outcome
# falls at an instant inside the window that nobody knows in advance.
commands:
  - {command: WAM1-CLOSE, start_s: 9.5,  duration_s: 1.0}
  - {command: WAM2-CLOSE, start_s: 33.5, duration_s: 1.0}
  - {command: WAM1-OPEN,  start_s: 35.5, duration_s: 1.0}
  - {command: WAM2-OPEN,  start_s: 54.5, duration_s: 1.0}

# What a command does to WAM2's grasp mode when all goes as planned: COMMAND: {from: to}.
# Pairs not listed leave the mode as it is.
outcomes:
  WAM2-CLOSE: {empty: both}       # WAM1 is holding the object at the hand-over point
  WAM1-OPEN:  {both: WAM2}
  WAM2-OPEN:  {WAM2: empty, both: empty}

# Scenarios (docs/model.md): changes to the nominal outcomes and command times.
scenarios:
  transfer: {}
  missed:                          # WAM2's grasp misses; it carries on regardless
    outcomes: {WAM2-CLOSE: {empty: empty}}
  stuck:                           # WAM1 does not release; the transfer is aborted after the
    outcomes: {WAM1-OPEN: {both: both}}   # pull-away shows it, and WAM2 lets go
    command_start_s: {WAM2-OPEN: 46.5}
  slipped:                         # at WAM1-OPEN the object slips through WAM2's hand
    outcomes: {WAM1-OPEN: {both: empty}}

# The task executive (paper Sec. 5, step 7): what WAM2 does after the pull-away.
# scripted: the timeline above, whatever happened. estimate-driven: at decision_time_s WAM2 holds
# still until its grasp-mode estimate is confident (a mode with probability >= the threshold, or
# the MAP mode at the timeout), then goes to the drop-off if the mode is WAM2, aborts the
# transfer if it is both (WAM2 opens, both arms back away), and backs away if it is empty.
# `handover simulate --policy` overrides the policy.
executive:
  policy: scripted
  decision_time_s: 46.0
  decision_timeout_s: 4.0
  probability_threshold: 0.9
  release_duration_s: 1.0
  move_duration_s: 4.0
  wam1_retreat_m: [0.35, 0.00, 0.45]
  wam2_retreat_m: [0.65, 0.00, 0.40]
