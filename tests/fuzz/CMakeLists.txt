# libFuzzer targets (clang only): the scenario loader, and compare's CSV and tolerance readers.
#   CXX=clang++ cmake -S . -B build-fuzz -DHEXBENCH_FUZZ=ON && cmake --build build-fuzz --target scenario_fuzzer compare_fuzzer
#   build-fuzz/tests/fuzz/scenario_fuzzer -max_total_time=600 corpus/ scenarios/ tests/data/bad_scenarios/
#   build-fuzz/tests/fuzz/compare_fuzzer -max_total_time=600 compare_corpus/ results/golden/table3/
add_executable(scenario_fuzzer scenario_fuzzer.cc)
target_link_libraries(scenario_fuzzer PRIVATE hexbench::sim_kinds hexbench_warnings)
target_compile_definitions(scenario_fuzzer PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(scenario_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)

add_executable(compare_fuzzer compare_fuzzer.cc)
target_link_libraries(compare_fuzzer PRIVATE hexbench::sim_report hexbench_warnings)
target_include_directories(compare_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_options(compare_fuzzer PRIVATE -fsanitize=fuzzer)
