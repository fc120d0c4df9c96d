hexbench_add_test(sim_kinds_test
  SOURCES
    calibration_kinds_test.cc
    compensation_table_test.cc
    failed_solves_test.cc
    key_coverage_test.cc
    monte_carlo_test.cc
    geometry_forms_test.cc
    hinge_sweep_test.cc
    modes_test.cc
    moves_test.cc
    notch_design_fea_test.cc
    scenario_test.cc
    table3_moves_test.cc
    table3_test.cc
  LIBS hexbench::sim_kinds yaml-cpp GTest::gmock)

# Every numeric key at both ends of its range through the kinds (one test per kind, for -j).
hexbench_add_test(range_ends_test
  SOURCES range_ends_test.cc
  LIBS hexbench::sim_kinds yaml-cpp GTest::gmock)
