handover_test(test_robot
  SOURCES test_arm_model.cpp test_impedance_controller.cpp test_reachability.cpp
          test_task_executive.cpp test_wam4_model.cpp
  LIBRARIES handover::robot ${orocos_kdl_LIBRARIES})
target_include_directories(test_robot PRIVATE ${orocos_kdl_INCLUDE_DIRS})
