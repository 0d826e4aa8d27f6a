handover_test(test_properties
  SOURCES test_formula.cpp test_robustness.cpp test_signals.cpp test_windows.cpp
  LIBRARIES handover::properties)
# A fixed seed, so a failure found once is found again.
handover_test(test_properties_random
  SOURCES test_robustness_property.cpp
  LIBRARIES handover::properties rapidcheck rapidcheck_gtest
  LABEL property
  ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=2000 max_size=60 verbose_progress=0")
handover_test(test_properties_statistics
  SOURCES test_sequential_test.cpp test_statistics.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_campaign
  SOURCES test_campaign_runner.cpp test_progress_reporter.cpp test_trial_executor.cpp
    test_trial_log.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_shrink
  SOURCES test_falsification.cpp test_shrink.cpp
  LIBRARIES handover::properties)
handover_test(test_fig14 SOURCES test_fig14.cpp LIBRARIES handover::properties LABEL slow)
handover_test(test_properties_trial
  SOURCES test_online_trial.cpp test_task_executive.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_suite
  SOURCES test_estimate_signals.cpp test_property_suite.cpp
  LIBRARIES handover::properties)
handover_test(test_properties_handover_campaign
  SOURCES test_distribution.cpp test_handover_campaign.cpp
  LIBRARIES handover::properties)
if(HANDOVER_WITH_MPI)
  handover_test(test_properties_mpi SOURCES test_mpi_trial_executor.cpp
    LIBRARIES handover::properties)
endif()
