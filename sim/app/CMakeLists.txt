# hexbench::sim_app — the batch runner (worker threads, result folders) and the `hexbench` program.

# The revision the program is built from, regenerated at every build (cmake/BuildInfo.cmake).
set(build_info ${CMAKE_CURRENT_BINARY_DIR}/generated/hexbench_revision.h)
add_custom_target(hexbench_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_info} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${build_info}
  COMMENT "Recording the git revision")

add_library(hexbench_sim_app
  build_info.cc
  hexapod_template.cc
  record_diff.cc
  result_folder.cc
  runner.cc
  shards.cc)
add_library(hexbench::sim_app ALIAS hexbench_sim_app)
add_dependencies(hexbench_sim_app hexbench_build_info)
target_include_directories(hexbench_sim_app PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hexbench_sim_app PUBLIC hexbench::sim_kinds hexbench::sim_report hexbench::sim_config Threads::Threads
  PRIVATE hexbench_warnings)
target_compile_definitions(hexbench_sim_app PRIVATE HEXBENCH_YAML_CPP_VERSION="${yaml-cpp_VERSION}"
  HEXBENCH_NLOHMANN_JSON_VERSION="${nlohmann_json_VERSION}" HEXBENCH_SIMBODY_VERSION="${Simbody_VERSION}")

# The commands of the program, one file each (commands/command.h), and the dispatcher.
add_library(hexbench_commands STATIC
  commands/check_command.cc
  commands/command_support.cc
  commands/compare_command.cc
  commands/fk_command.cc
  commands/init_command.cc
  commands/ik_command.cc
  commands/list_command.cc
  commands/merge_command.cc
  commands/run_command.cc
  commands/slurm_command.cc)
target_link_libraries(hexbench_commands PUBLIC hexbench::sim_app CLI11::CLI11 PRIVATE hexbench_warnings)
target_compile_definitions(hexbench_commands PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hexbench hexbench_main.cc)
target_link_libraries(hexbench PRIVATE hexbench_commands hexbench_warnings)
# The program stays at build/sim/hexbench, where the README and the tests look for it.
set_target_properties(hexbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sim)
