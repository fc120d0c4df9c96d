hexbench_add_test(sim_report_test
  SOURCES plot_test.cc report_page_test.cc results_test.cc
  LIBS hexbench::sim_report GTest::gmock)
