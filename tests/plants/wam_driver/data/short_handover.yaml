# An 8 s hand-over in the compact layout of configs/plant_arm.yaml (configs/task_arm.yaml's
# steps, closer together): WAM1 picks the object up where it stands, WAM2 comes within 1 cm,
# closes, WAM1 lets go, WAM2 pulls away with it and opens. For the driver's end-to-end test on
# the simulated WAM, which must stay short.
duration_s: 8.0
initial_mode: empty

wam1:
  waypoints:
    - {time_s: 0.0, position_m: [0.40, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 1.5, position_m: [0.40, 0.00, 0.35], q3_rad: 0.0}
    - {time_s: 3.0, position_m: [0.40, 0.00, 0.38], q3_rad: 0.0}   # lifted 3 cm
    - {time_s: 5.5, position_m: [0.40, 0.00, 0.38], q3_rad: 0.0}
    - {time_s: 7.5, position_m: [0.32, 0.00, 0.42], q3_rad: 0.0}   # back away

wam2:
  waypoints:
    - {time_s: 0.0, position_m: [0.50, 0.00, 0.38], q3_rad: 0.0}
    - {time_s: 1.0, position_m: [0.50, 0.00, 0.38], q3_rad: 0.0}
    - {time_s: 3.5, position_m: [0.41, 0.00, 0.38], q3_rad: 0.0}   # 1 cm off WAM1's set point
    - {time_s: 5.5, position_m: [0.41, 0.00, 0.38], q3_rad: 0.0}
    - {time_s: 7.5, position_m: [0.50, 0.00, 0.38], q3_rad: 0.0}   # pull-away: 9 cm

commands:
  - {command: WAM1-CLOSE, start_s: 0.5, duration_s: 0.5}
  - {command: WAM2-CLOSE, start_s: 3.8, duration_s: 0.5}
  - {command: WAM1-OPEN,  start_s: 4.8, duration_s: 0.5}
  - {command: WAM2-OPEN,  start_s: 7.6, duration_s: 0.3}

outcomes:
  WAM2-CLOSE: {empty: both}
  WAM1-OPEN:  {both: WAM2}
  WAM2-OPEN:  {WAM2: empty, both: empty}

scenarios:
  transfer: {}

executive:
  policy: scripted
  decision_time_s: 6.0
  decision_timeout_s: 1.0
  probability_threshold: 0.9
  release_duration_s: 0.5
  move_duration_s: 1.0
  wam1_retreat_m: [0.32, 0.00, 0.42]
  wam2_retreat_m: [0.50, 0.00, 0.38]
