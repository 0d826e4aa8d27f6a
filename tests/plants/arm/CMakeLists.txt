handover_test(test_plants_arm
  SOURCES test_encoder_observation.cpp test_grasp_attachments.cpp test_two_arm_plant.cpp
    test_two_arm_plant_config.cpp
  LIBRARIES handover::plants)
