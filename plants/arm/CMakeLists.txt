# The WAM4 arm: parameters, kinematics and dynamics (orocos-kdl), impedance control, planner check.
target_sources(handover_plants PRIVATE
  arm_model.cpp
  impedance_controller.cpp
  reachability.cpp
  wam4_model.cpp
)
