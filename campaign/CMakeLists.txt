# The generic Monte-Carlo engine: parameter distributions, trial executors (threads, MPI),
# the resumable trial log, statistics, sequential tests and requirements, shrinking and
# falsification, rare-event estimation, JUnit reports.
# Nothing hand-over specific.
# Boost.Math is header-only (Debian package libboost-dev); only the .cpp files use it.
find_package(Boost 1.74 REQUIRED)
# pagmo2's global optimisers for falsification (Debian package libpagmo-dev); only
# pagmo_falsification.cpp includes its headers.
find_package(Pagmo REQUIRED)

add_library(handover_campaign
  campaign_diff.cpp
  campaign_fingerprint.cpp
  campaign_junit.cpp
  campaign_report.cpp
  campaign_runner.cpp
  distributed_campaign.cpp
  distribution.cpp
  falsification.cpp
  falsification_search.cpp
  html.cpp
  index_order.cpp
  junit_xml.cpp
  pagmo_falsification.cpp
  progress_reporter.cpp
  rare_event.cpp
  requirement.cpp
  sequential_test.cpp
  shrink.cpp
  statistics.cpp
  trial_executor.cpp
  trial_log.cpp
)
add_library(handover::campaign ALIAS handover_campaign)
target_link_libraries(handover_campaign
  PUBLIC handover::core TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE Boost::headers Pagmo::pagmo)
if(HANDOVER_WITH_MPI)
  target_sources(handover_campaign PRIVATE mpi_trial_executor.cpp)
  set_source_files_properties(distributed_campaign.cpp PROPERTIES COMPILE_DEFINITIONS HANDOVER_WITH_MPI)
  target_link_libraries(handover_campaign PRIVATE MPI::MPI_CXX)
endif()
