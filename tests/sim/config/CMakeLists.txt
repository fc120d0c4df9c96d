hexbench_add_test(sim_config_test
  SOURCES
    fea_hinge_config_test.cc
    hexapod_config_test.cc
    requirements_test.cc
    hexapod_variation_test.cc
    yaml_reader_test.cc
  LIBS hexbench::sim_config GTest::gmock)
