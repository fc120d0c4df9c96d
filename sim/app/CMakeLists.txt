# hexbench::sim_app — the batch runner (worker threads, result folders) and the `hexbench` program.
add_library(hexbench_sim_app
  runner.cc)
add_library(hexbench::sim_app ALIAS hexbench_sim_app)
target_include_directories(hexbench_sim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexbench_sim_app PUBLIC hexbench::sim_kinds hexbench::sim_report Threads::Threads
  PRIVATE hexbench_warnings)
target_compile_definitions(hexbench_sim_app PRIVATE
  HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEXBENCH_VERSION="${PROJECT_VERSION}"
  HEXBENCH_YAML_CPP_VERSION="${yaml-cpp_VERSION}")

add_executable(hexbench hexbench_main.cc)
target_link_libraries(hexbench PRIVATE hexbench::sim_app CLI11::CLI11 hexbench_warnings)
target_compile_definitions(hexbench PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The program stays at build/sim/hexbench, where the README and the tests look for it.
set_target_properties(hexbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sim)
