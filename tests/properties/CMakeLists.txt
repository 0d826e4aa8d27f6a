handover_test(test_properties_statistics
  SOURCES test_sequential_test.cpp test_statistics.cpp
  LIBRARIES handover::properties)
