handover_test(test_plants
  SOURCES test_cvode_integrator.cpp test_plant.cpp endpoint/test_endpoint_plant.cpp
    replay/test_trace_plant.cpp replay/test_trace_import.cpp
  LIBRARIES handover::plants)
add_subdirectory(arm)
add_subdirectory(bullet)
