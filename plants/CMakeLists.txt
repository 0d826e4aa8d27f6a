find_package(orocos_kdl REQUIRED)

add_library(handover_plants
  cvode_integrator.cpp
  plant.cpp
  endpoint/endpoint_plant.cpp
  replay/trace_plant.cpp
  replay/trace_import.cpp
)
add_library(handover::plants ALIAS handover_plants)
target_link_libraries(handover_plants PUBLIC handover::core SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense ${orocos_kdl_LIBRARIES})
target_include_directories(handover_plants PUBLIC ${orocos_kdl_INCLUDE_DIRS})
# The arm model, controller and planner checks add their sources from arm/.
add_subdirectory(arm)
# The Bullet contact plant adds its sources from bullet/.
add_subdirectory(bullet)
