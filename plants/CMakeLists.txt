add_library(handover_plants
  cvode_integrator.cpp
  plant.cpp
  plant_factory.cpp
  endpoint/endpoint_plant.cpp
  replay/trace_plant.cpp
  replay/trace_import.cpp
)
add_library(handover::plants ALIAS handover_plants)
target_link_libraries(handover_plants PUBLIC handover::core SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
# The arm model, controller and planner checks add their sources from arm/.
add_subdirectory(arm)
# The real WAM driver: its libbarrett-free part here, the adapter when HANDOVER_WITH_LIBBARRETT.
add_subdirectory(wam_driver)
# The Bullet contact plant adds its sources from bullet/.
add_subdirectory(bullet)
