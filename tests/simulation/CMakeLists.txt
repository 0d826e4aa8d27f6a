handover_test(test_simulation SOURCES test_online_trial.cpp LIBRARIES handover::simulation)
