add_library(handover_plants
  cvode_integrator.cpp
  encoder_noise.cpp
  plant.cpp
  plant_factory.cpp
  endpoint/endpoint_plant.cpp
  replay/trace_plant.cpp
  replay/trace_import.cpp
)
add_library(handover::plants ALIAS handover_plants)
target_link_libraries(handover_plants PUBLIC handover::core handover::robot SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
# The two-arm plant adds its sources from arm/.
add_subdirectory(arm)
# The real WAM driver: its libbarrett-free part here, the adapter over one of two libbarretts.
add_subdirectory(wam_driver)
# The Bullet contact plant adds its sources from bullet/ (HANDOVER_WITH_BULLET).
if(HANDOVER_WITH_BULLET)
  add_subdirectory(bullet)
  target_compile_definitions(handover_plants PRIVATE HANDOVER_WITH_BULLET)
endif()
