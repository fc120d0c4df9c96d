# A test that runs the built `hexbench` program (HEXBENCH_BINARY) as a user would.
function(hexbench_add_program_test name source)
  hexbench_add_test(${name} SOURCES ${source} LIBS hexbench::common GTest::gmock)
  target_compile_definitions(${name} PRIVATE HEXBENCH_BINARY="$<TARGET_FILE:hexbench>")
  add_dependencies(${name} hexbench)
endfunction()

# Checks the program's output and exit codes.
hexbench_add_program_test(cli_test cli_test.cc)

# The default suite against the golden references, as CI runs it.
add_test(NAME golden_regression
  COMMAND ${CMAKE_COMMAND} -DHEXBENCH=$<TARGET_FILE:hexbench> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regression_results -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_regression.cmake)

hexbench_add_program_test(shards_test shards_test.cc)

hexbench_add_program_test(bad_scenarios_test bad_scenarios_test.cc)

hexbench_add_test(runner_test
  SOURCES runner_test.cc
  LIBS hexbench::sim_app GTest::gmock)
target_compile_definitions(runner_test PRIVATE HEXBENCH_BINARY="$<TARGET_FILE:hexbench>")
add_dependencies(runner_test hexbench)

# The reliability suite: kills at random moments, a full disk, concurrent runs, hostile paths.
# Its own label (ctest -L reliability); .ci/run runs it with everything else.
add_executable(reliability_test reliability_test.cc)
target_link_libraries(reliability_test PRIVATE hexbench::sim_app GTest::gmock GTest::gtest_main hexbench_warnings)
target_include_directories(reliability_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(reliability_test PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    HEXBENCH_BINARY="$<TARGET_FILE:hexbench>")
add_dependencies(reliability_test hexbench)
gtest_discover_tests(reliability_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS reliability TIMEOUT 600)

# Slurm for real: a one-node cluster on localhost, a 4-shard job array and its merge, compared
# with one run (tests/slurm/slurm_test.sh; skipped, exit 77, without root or slurm-wlm and munge).
# Serial: it holds Slurm's ports and both cores.
add_test(NAME slurm_cluster COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/slurm_test.sh $<TARGET_FILE:hexbench>)
set_tests_properties(slurm_cluster PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# Hostile names through a file name, a record and a merge: nothing reaches a shell.
hexbench_add_program_test(hostile_names_test hostile_names_test.cc)

# Signals and pipes around a run, and the run lock.
hexbench_add_program_test(signals_test signals_test.cc)

hexbench_add_test(init_test
  SOURCES init_test.cc
  LIBS hexbench::sim_app GTest::gmock)
target_compile_definitions(init_test PRIVATE HEXBENCH_BINARY="$<TARGET_FILE:hexbench>")
add_dependencies(init_test hexbench)

# The run index in a real browser (Debian's chromium, headless): renders without console messages,
# every image and link resolves, a row per scenario, sorting works; leaves index_screenshot.png.
hexbench_add_program_test(index_browser_test index_browser_test.cc)

hexbench_add_test(record_diff_test
  SOURCES record_diff_test.cc
  LIBS hexbench::sim_app GTest::gmock)
