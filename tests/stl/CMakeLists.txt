handover_test(test_stl
  SOURCES test_formula.cpp test_robustness.cpp test_signals.cpp test_windows.cpp
  LIBRARIES handover::stl)
# A fixed seed, so a failure found once is found again.
handover_test(test_stl_random
  SOURCES test_robustness_property.cpp
  LIBRARIES handover::stl rapidcheck rapidcheck_gtest
  LABEL property
  ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=2000 max_size=60 verbose_progress=0")
