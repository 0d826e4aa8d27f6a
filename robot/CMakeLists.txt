# The software under test besides the estimator: the WAM4 arm model the controllers believe,
# the impedance controller, the planner's reachability check and the task executive.
add_library(handover_robot
  arm_model.cpp
  impedance_controller.cpp
  reachability.cpp
  task_executive.cpp
  wam4_model.cpp
)
add_library(handover::robot ALIAS handover_robot)
target_link_libraries(handover_robot PUBLIC handover::core handover::pha)
