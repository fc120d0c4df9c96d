# Benchmark programs: built by default, run by hand, not by CTest. Each exits non-zero when a
# speed target is missed.
add_executable(kinematics_benchmark kinematics_benchmark.cc)
target_link_libraries(kinematics_benchmark PRIVATE hexbench::kinematics benchmark::benchmark hexbench_warnings)
target_include_directories(kinematics_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(compliant_benchmark compliant_benchmark.cc)
target_link_libraries(compliant_benchmark PRIVATE hexbench::sim_app benchmark::benchmark hexbench_warnings)
target_include_directories(compliant_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(compliant_benchmark PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(modal_benchmark modal_benchmark.cc)
target_link_libraries(modal_benchmark PRIVATE hexbench::sim_model hexbench::sim_config benchmark::benchmark hexbench_warnings)
target_include_directories(modal_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(modal_benchmark PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(compensation_benchmark compensation_benchmark.cc)
target_link_libraries(compensation_benchmark PRIVATE hexbench::sim_model hexbench::sim_config benchmark::benchmark hexbench_warnings)
target_include_directories(compensation_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(compensation_benchmark PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(monte_carlo_benchmark monte_carlo_benchmark.cc)
target_link_libraries(monte_carlo_benchmark PRIVATE hexbench::sim_kinds benchmark::benchmark hexbench_warnings)
target_include_directories(monte_carlo_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(monte_carlo_benchmark PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
