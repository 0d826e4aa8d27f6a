add_library(handover_properties
  formula.cpp
  robustness.cpp
  signals.cpp
  windows.cpp
)
add_library(handover::properties ALIAS handover_properties)
target_link_libraries(handover_properties PUBLIC handover::core)
