# The hand-over harness: the task's signals and property suites, the hand-over campaign
# (trial parameters, faults, counterexamples, falsification, rare-event estimates) and Fig. 14 (a campaign and its
# report).
add_library(handover_properties
  campaign_config.cpp
  campaign_falsification.cpp
  campaign_output.cpp
  campaign_rare_event.cpp
  campaign_report_html.cpp
  counterexample.cpp
  coverage.cpp
  estimate_signals.cpp
  failure_traces.cpp
  falsification_report.cpp
  falsification_validation.cpp
  fig14.cpp
  fig14_campaign.cpp
  fig14_config.cpp
  handover_campaign.cpp
  kept_failures.cpp
  property_suite.cpp
)
add_library(handover::properties ALIAS handover_properties)
target_link_libraries(handover_properties
  PUBLIC handover::simulation handover::campaign handover::stl handover::plants handover::pha
         handover::core TBB::tbb nlohmann_json::nlohmann_json)
