handover_test(test_plants_bullet
  SOURCES test_bullet_scene.cpp test_contact_mode.cpp test_bullet_plant_config.cpp
  LIBRARIES handover::plants)
# Whole 60 s runs of each scenario: minutes, not seconds.
handover_test(test_plants_bullet_runs
  SOURCES test_bullet_plant.cpp test_bullet_transfer_rate.cpp
  LIBRARIES handover::plants handover::properties TBB::tbb
  LABEL slow)
