handover_test(test_plants
  SOURCES test_cvode_integrator.cpp test_plant.cpp test_plant_factory.cpp endpoint/test_endpoint_plant.cpp
    replay/test_trace_plant.cpp replay/test_trace_import.cpp
  LIBRARIES handover::plants ${orocos_kdl_LIBRARIES})
target_include_directories(test_plants PRIVATE ${orocos_kdl_INCLUDE_DIRS})
add_subdirectory(arm)
add_subdirectory(wam_driver)
if(HANDOVER_WITH_BULLET)
  add_subdirectory(bullet)
endif()
