# Boost.Math is header-only (Debian package libboost-dev); only the .cpp files use it.
find_package(Boost 1.74 REQUIRED)

add_library(handover_properties
  campaign_config.cpp
  campaign_falsification.cpp
  campaign_runner.cpp
  counterexample.cpp
  distributed_campaign.cpp
  distribution.cpp
  falsification.cpp
  estimate_signals.cpp
  fig14.cpp
  formula.cpp
  handover_campaign.cpp
  online_trial.cpp
  progress_reporter.cpp
  property_suite.cpp
  robustness.cpp
  sequential_test.cpp
  shrink.cpp
  signals.cpp
  statistics.cpp
  task_executive.cpp
  trial_executor.cpp
  trial_log.cpp
  windows.cpp
)
add_library(handover::properties ALIAS handover_properties)
target_link_libraries(handover_properties
  PUBLIC handover::core handover::plants handover::pha TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE Boost::headers)
if(HANDOVER_WITH_MPI)
  target_sources(handover_properties PRIVATE mpi_trial_executor.cpp)
  set_source_files_properties(distributed_campaign.cpp PROPERTIES COMPILE_DEFINITIONS HANDOVER_WITH_MPI)
  target_link_libraries(handover_properties PRIVATE MPI::MPI_CXX)
endif()
