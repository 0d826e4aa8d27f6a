handover_test(test_core
  SOURCES test_atomic_file.cpp test_config.cpp test_config_overrides.cpp test_config_schema.cpp test_edit_distance.cpp test_levenberg_marquardt.cpp test_random.cpp test_task.cpp test_trace.cpp test_trace_comparison.cpp
    test_trace_resampling.cpp test_trajectory.cpp
  LIBRARIES handover::core)
