add_library(handover_plants
  cvode_integrator.cpp
  plant.cpp
  endpoint/endpoint_plant.cpp
)
add_library(handover::plants ALIAS handover_plants)
target_link_libraries(handover_plants PUBLIC handover::core SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
