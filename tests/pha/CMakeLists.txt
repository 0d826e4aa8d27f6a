handover_test(test_pha SOURCES test_model.cpp LIBRARIES handover::pha handover::plants)
