hexbench_add_test(sim_model_test
  SOURCES
    build_flags_test.cc
    compliant_model_test.cc
    convergence_test.cc
    hinge_force_test.cc
    modal_test.cc
    compensation_test.cc
    parameter_sensitivity_test.cc
  LIBS hexbench::sim_model hexbench::sim_model_comparison hexbench::sim_config SimTKsimbody GTest::gmock)
