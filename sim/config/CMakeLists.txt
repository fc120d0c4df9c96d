# hexbench::sim_config — the hexapod description as plain structs (hexapod_config.h: no yaml-cpp)
# and the strict YAML reading that fills it (yaml_reader.h, hexapod_reader.h: yaml-cpp).
add_library(hexbench_sim_config
  hexapod_config.cc
  hexapod_reader.cc
  yaml_reader.cc)
add_library(hexbench::sim_config ALIAS hexbench_sim_config)
target_include_directories(hexbench_sim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexbench_sim_config PUBLIC hexbench::kinematics hexbench::hinge_model hexbench::common yaml-cpp
  PRIVATE hexbench_warnings)
