add_library(handover_core
  atomic_file.cpp
  config.cpp
  config_overrides.cpp
  csv.cpp
  error.cpp
  impedance_parameters.cpp
  levenberg_marquardt.cpp
  modes.cpp
  random.cpp
  shipped_config.cpp
  task.cpp
  text_file.cpp
  trace.cpp
  trace_alignment.cpp
  trace_comparison.cpp
  trace_resampling.cpp
  trajectory.cpp
)
add_library(handover::core ALIAS handover_core)
target_include_directories(handover_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(handover_core PUBLIC Eigen3::Eigen yaml-cpp)
target_compile_definitions(handover_core PUBLIC
  HANDOVER_CONFIG_DIR="${HANDOVER_CONFIG_DIR}")
