add_library(handover_properties
  fig14.cpp
)
add_library(handover::properties ALIAS handover_properties)
target_link_libraries(handover_properties PUBLIC handover::core handover::plants handover::pha
  TBB::tbb nlohmann_json::nlohmann_json)
