add_library(handover_core
  atomic_file.cpp
  config.cpp
  config_schema.cpp
  content_hash.cpp
  config_overrides.cpp
  csv.cpp
  edit_distance.cpp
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
# Every layer includes from the repository root ("pha/model.hpp"); installed, from include/handover.
target_include_directories(handover_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/handover>)
target_link_libraries(handover_core PUBLIC Eigen3::Eigen yaml-cpp)
# The source tree's configs: the fallback when neither $HANDOVER_CONFIG_DIR nor an installed
# share/handover/configs is there (core/shipped_config.hpp); the tests read them too.
target_compile_definitions(handover_core PUBLIC
  $<BUILD_INTERFACE:HANDOVER_CONFIG_DIR="${HANDOVER_CONFIG_DIR}">)
