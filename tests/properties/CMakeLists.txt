handover_test(test_properties
  SOURCES test_formula.cpp test_robustness.cpp test_signals.cpp test_windows.cpp
  LIBRARIES handover::properties)
# A fixed seed, so a failure found once is found again.
handover_test(test_properties_random
  SOURCES test_robustness_property.cpp
  LIBRARIES handover::properties rapidcheck rapidcheck_gtest
  LABEL property
  ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=2000 max_size=60 verbose_progress=0")
