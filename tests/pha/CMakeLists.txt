handover_test(test_pha
  SOURCES test_model.cpp test_discretisation.cpp test_kalman.cpp test_kbest.cpp test_scoring.cpp
    test_estimator.cpp test_imm.cpp test_gpb2.cpp test_innovation_consistency.cpp
    test_impedance_calibration.cpp test_resets.cpp test_fast_path.cpp
  LIBRARIES handover::pha handover::plants)
