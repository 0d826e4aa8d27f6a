# Bounded signal temporal logic: formulas, signals, robustness. Knows traces, nothing else.
add_library(handover_stl
  formula.cpp
  robustness.cpp
  signals.cpp
  windows.cpp
)
add_library(handover::stl ALIAS handover_stl)
target_link_libraries(handover_stl PUBLIC handover::core)
