# orocos-kdl is the independent reference the arm model is tested against (tests/support/kdl_arm.hpp).
find_package(orocos_kdl REQUIRED)
handover_test(test_plants_arm
  SOURCES test_arm_model.cpp test_grasp_attachments.cpp test_impedance_controller.cpp
          test_reachability.cpp test_two_arm_plant.cpp test_two_arm_plant_config.cpp
          test_wam4_model.cpp
  LIBRARIES handover::plants ${orocos_kdl_LIBRARIES})
target_include_directories(test_plants_arm PRIVATE ${orocos_kdl_INCLUDE_DIRS})
