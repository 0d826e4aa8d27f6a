# Boost.Math (header-only) gives the χ² bounds of the innovation consistency check.
find_package(Boost 1.74 REQUIRED)

add_library(handover_pha
  discretisation.cpp
  estimator.cpp
  exact.cpp
  flagged_mixture.cpp
  gpb2.cpp
  imm.cpp
  impedance_calibration.cpp
  innovation_consistency.cpp
  kalman.cpp
  kbest.cpp
  mode_transitions.cpp
  moment_matching.cpp
  model.cpp
  scoring.cpp
  trace_estimation.cpp
)
add_library(handover::pha ALIAS handover_pha)
target_link_libraries(handover_pha PUBLIC handover::core nlohmann_json::nlohmann_json)
target_link_libraries(handover_pha PRIVATE Boost::headers)
