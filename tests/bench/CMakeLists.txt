# Benchmark programs: built by default; run by hand (./dev.sh bench) for their timings, each
# exiting non-zero when a speed target is missed. CTest runs each once with --smoke (small
# problems, no timing checked), so that a benchmark that no longer runs fails CI. Each reads its
# scenarios at run time (--scenarios DIR; default: scenarios in the working folder).
function(hexbench_add_benchmark name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark hexbench_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME ${name}_smoke COMMAND ${name} --smoke --scenarios ${PROJECT_SOURCE_DIR}/scenarios)
endfunction()

hexbench_add_benchmark(kinematics_benchmark hexbench::kinematics)
hexbench_add_benchmark(compliant_benchmark hexbench::sim_app hexbench::sim_model_comparison)
hexbench_add_benchmark(modal_benchmark hexbench::sim_model hexbench::sim_config)
hexbench_add_benchmark(compensation_benchmark hexbench::sim_model hexbench::sim_config)
hexbench_add_benchmark(monte_carlo_benchmark hexbench::sim_kinds)
hexbench_add_benchmark(fea_benchmark hexbench::hinge_model)
hexbench_add_benchmark(calibration_benchmark hexbench::sim_calibration hexbench::sim_config)
