# Two targets, so that the model's users never see yaml-cpp:
# hexbench::sim_hexapod — the hexapod description as plain structs (hexapod_config.h, no yaml-cpp);
# hexbench::sim_config — the strict YAML reading that fills it (yaml_reader.h, hexapod_reader.h).
add_library(hexbench_sim_hexapod
  hexapod_config.cc
  requirements.cc)
add_library(hexbench::sim_hexapod ALIAS hexbench_sim_hexapod)
target_include_directories(hexbench_sim_hexapod PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${HEXBENCH_INCLUDE_DIR}>)
target_link_libraries(hexbench_sim_hexapod PUBLIC hexbench::kinematics hexbench::hinge_model hexbench::common
  PRIVATE $<BUILD_INTERFACE:hexbench_warnings>)

add_library(hexbench_sim_config
  fea_hinges.cc
  hexapod_reader.cc
  hexapod_variation.cc
  requirements_reader.cc
  yaml_reader.cc)
add_library(hexbench::sim_config ALIAS hexbench_sim_config)
target_include_directories(hexbench_sim_config PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${HEXBENCH_INCLUDE_DIR}>)
target_link_libraries(hexbench_sim_config PUBLIC hexbench::sim_hexapod yaml-cpp PRIVATE $<BUILD_INTERFACE:hexbench_warnings>)
