# configs/task_arm.yaml for the Bullet plant (configs/plant_bullet.yaml): the same task, but
# WAM1 comes down onto the pick-up table from 10 cm above and lifts straight up again, so that
# its open pads (across its tool's horizontal y axis) pass beside the object instead of
# sweeping through it. From task_arm.yaml: the hand-over task of the paper's Sec. 5 in the
# compact layout of the two-arm plant (configs/plant_arm.yaml): WAM2's base 0.8 m along +x facing WAM1, and
# waypoints nearer the shoulders, so that holding the 2.05 kg object needs at most 90 % of any
# joint's torque limit (configs/task.yaml's layout saturates J2 from 1.175 kg;
# tests/plants/arm/test_reachability.cpp, CompactLayoutHoldsTheHeaviestObject).
# World frame: z up, WAM1's base at the origin.
# Positions in metres, times in seconds, q3 (elbow twist) in radians.
duration_s: 60.0
initial_mode: empty

wam1:                     # the giver
  waypoints:
    - {time_s: 0.0,  position_m: [0.30, 0.00, 0.40], q3_rad: 0.0}
    - {time_s: 6.0,  position_m: [0.30, -0.25, 0.30], q3_rad: 0.0}   # above the pick-up point
    - {time_s: 9.0,  position_m: [0.30, -0.25, 0.20], q3_rad: 0.0}   # pick-up point
    - {time_s: 11.0, position_m: [0.30, -0.25, 0.20], q3_rad: 0.0}   # WAM1-CLOSE about 10 s
    - {time_s: 14.0, position_m: [0.30, -0.25, 0.30], q3_rad: 0.0}   # lifted straight up
    - {time_s: 25.0, position_m: [0.40, 0.00, 0.35], q3_rad: 0.0}    # hand-over point
    - {time_s: 47.0, position_m: [0.40, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 55.0, position_m: [0.30, 0.00, 0.45], q3_rad: 0.0}    # back away

wam2:                     # the recipient, whose grasp mode is estimated
  waypoints:
    - {time_s: 0.0,  position_m: [0.55, 0.00, 0.40], q3_rad: 0.0}
    - {time_s: 15.0, position_m: [0.55, 0.00, 0.40], q3_rad: 0.0}
    - {time_s: 33.0, position_m: [0.41, 0.00, 0.35], q3_rad: 0.0}    # 1 cm off WAM1's set point
    # Two probes, 2 cm along x and back in 0.8 s, after WAM2-CLOSE and after WAM1-OPEN: on this
    # plant a grasp or a release that changes no force shows nothing while nothing moves, and
    # WAM2 moves its full 2 cm only if it alone carries what it holds (docs/bullet_plant.md).
    - {time_s: 34.6, position_m: [0.41, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 35.0, position_m: [0.43, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 35.4, position_m: [0.41, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 36.6, position_m: [0.41, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 37.0, position_m: [0.43, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 37.4, position_m: [0.41, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 38.0, position_m: [0.41, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 46.0, position_m: [0.51, 0.00, 0.35], q3_rad: 0.0}    # pull-away: 10 cm
    - {time_s: 54.0, position_m: [0.50, 0.25, 0.20], q3_rad: 0.0}    # drop-off point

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
