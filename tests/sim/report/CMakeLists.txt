hexbench_add_test(sim_report_test
  SOURCES results_test.cc
  LIBS hexbench::sim_report GTest::gmock)
