# The simulated WAM (plants/wam_driver/simulated_wam; docs/hardware.md): the "bus" the
# simulated libbarrett's ProductManager opens when the driver is built without Barrett's
# libbarrett. The driver gets it as its product_manager_config (configs/wam_driver_simulated.yaml).
# The world is a two-arm plant trial: its WAM2 is the simulated WAM, driven by the driver's
# torques; its WAM1 follows the task under its own controller, as a second arm would.
plant_file: plant_arm.yaml   # the world (the compact layout: run the driver on task_arm.yaml)
task_file: task_arm.yaml     # WAM1's set points and the hand-command windows; the driver's task
scenario: transfer           # what each hand command does to the grasp (the task's outcomes)
object_mass_kg: 2.05
seed: 1                      # the world trial's streams: encoder offsets, grasp instants
trial: 0
real_time_factor: 20.0       # simulated seconds per wall-clock second, at most
# libbarrett's joint hold (moveTo, and the driver's hold after a trial): PD per joint, plus
# gravity compensation with the world's own masses (a calibrated arm).
hold_stiffness_N_m_per_rad: [900.0, 2500.0, 600.0, 500.0]
hold_damping_N_m_s_per_rad: [10.0, 20.0, 5.0, 2.0]
rest_tolerance_rad: 0.02     # moveTo before the first trial must name the rest pose within this
# Faults at the hardware boundary (all off when absent):
#   faults:
#     drop_from_s: 2.0             # the execution manager skips dropped_ticks periods from here
#     dropped_ticks: 10
#     stall_at_s: 3.0              # the loop stops for stall_wall_s of wall-clock time
#     stall_wall_s: 2.0
#     puck_torque_limit_N_m: [20, 20, 10, 10]     # pucks clip torques silently
#     safety_torque_limit_N_m: [40, 40, 20, 20]   # beyond: torque fault, safety module idle
#     estop_at_s: 5.0              # the E-stop is pressed
