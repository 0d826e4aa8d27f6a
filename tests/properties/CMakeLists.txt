handover_test(test_fig14 SOURCES test_fig14.cpp LIBRARIES handover::properties LABEL slow)
handover_test(test_fig14_campaign SOURCES test_fig14_campaign.cpp LIBRARIES handover::properties)
handover_test(test_properties_suite
  SOURCES test_estimate_signals.cpp test_property_suite.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_handover_campaign
  SOURCES test_handover_campaign.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_coverage
  SOURCES test_coverage.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_falsification
  SOURCES test_falsification_report.cpp test_falsification_validation.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_rare_event
  SOURCES test_campaign_rare_event.cpp
  LIBRARIES handover::properties)
