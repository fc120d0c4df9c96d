hexbench_add_test(sim_calibration_test
  SOURCES
    calibration_test.cc
  LIBS hexbench::sim_calibration hexbench::sim_config GTest::gmock)
