handover_test(test_simulation
  SOURCES test_classify_outcome.cpp test_online_trial.cpp
  LIBRARIES handover::simulation)
