handover_test(test_campaign_statistics
  SOURCES test_rare_event.cpp test_requirement.cpp test_sequential_test.cpp test_statistics.cpp
  LIBRARIES handover::campaign)
handover_test(test_campaign
  SOURCES test_campaign_diff.cpp test_campaign_fingerprint.cpp test_campaign_report.cpp
    test_campaign_runner.cpp test_distribution.cpp test_junit_xml.cpp test_index_order.cpp
    test_progress_reporter.cpp test_trial_executor.cpp test_trial_log.cpp
  LIBRARIES handover::campaign)
handover_test(test_campaign_shrink
  SOURCES test_falsification.cpp test_pagmo_falsification.cpp test_shrink.cpp
  LIBRARIES handover::campaign)
if(HANDOVER_WITH_MPI)
  handover_test(test_campaign_mpi SOURCES test_mpi_trial_executor.cpp
    LIBRARIES handover::campaign)
endif()
