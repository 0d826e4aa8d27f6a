handover_test(test_core
  SOURCES test_config.cpp test_random.cpp test_task.cpp test_trace.cpp test_trajectory.cpp
  LIBRARIES handover::core)
