handover_test(test_properties_statistics
  SOURCES test_sequential_test.cpp test_statistics.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_campaign
  SOURCES test_campaign_runner.cpp test_progress_reporter.cpp test_trial_log.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_shrink
  SOURCES test_shrink.cpp
  LIBRARIES handover::properties)
