# Boost.Math is header-only (Debian package libboost-dev); only the .cpp files use it.
find_package(Boost 1.74 REQUIRED)

add_library(handover_properties
  campaign_runner.cpp
  progress_reporter.cpp
  sequential_test.cpp
  shrink.cpp
  statistics.cpp
  trial_log.cpp
)
add_library(handover::properties ALIAS handover_properties)
target_link_libraries(handover_properties
  PUBLIC handover::core TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE Boost::headers)
