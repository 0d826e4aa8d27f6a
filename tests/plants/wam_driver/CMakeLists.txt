handover_test(test_plants_wam_driver
  SOURCES test_wam_recording.cpp test_wam_driver_config.cpp test_wam_tick.cpp
  LIBRARIES handover::plants ${CMAKE_DL_LIBS})
# The libbarrett adapter and the driver plant on the simulated WAM (the default build).
if(TARGET handover_simulated_libbarrett)
  handover_test(test_wam_driver_simulated
    SOURCES test_simulated_wam.cpp
    LIBRARIES handover::wam_driver handover::simulation handover_simulated_libbarrett)
endif()
