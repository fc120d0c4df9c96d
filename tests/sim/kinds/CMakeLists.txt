hexbench_add_test(sim_kinds_test
  SOURCES key_coverage_test.cc
  LIBS hexbench::sim_kinds yaml-cpp GTest::gmock)
