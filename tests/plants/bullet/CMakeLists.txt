handover_test(test_plants_bullet
  SOURCES test_bullet_scene.cpp test_contact_mode.cpp test_bullet_plant_config.cpp
    test_transfer_outcome.cpp
  LIBRARIES handover::plants)
# A 12 s run with the estimator in the loop, written as a frames file.
handover_test(test_plants_bullet_frames
  SOURCES test_bullet_frames.cpp
  LIBRARIES handover::simulation nlohmann_json::nlohmann_json)
# Whole 60 s runs of each scenario: minutes, not seconds.
handover_test(test_plants_bullet_runs
  SOURCES test_bullet_plant.cpp test_bullet_transfer_rate.cpp
  LIBRARIES handover::simulation handover::campaign TBB::tbb
  LABEL slow)
