hexbench_add_test(sim_rig_test
  SOURCES
    drive_train_test.cc
    positioning_test.cc
    reading_statistics_test.cc
  LIBS hexbench::sim_rig hexbench::sim_config GTest::gmock)
