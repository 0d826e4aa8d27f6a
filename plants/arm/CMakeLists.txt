# The WAM4 arm: parameters, kinematics and dynamics, impedance control, planner check.
target_sources(handover_plants PRIVATE
  arm_model.cpp
  encoder_observation.cpp
  grasp_attachments.cpp
  impedance_controller.cpp
  reachability.cpp
  two_arm_dynamics.cpp
  two_arm_plant.cpp
  two_arm_plant_config.cpp
  wam4_model.cpp
)
