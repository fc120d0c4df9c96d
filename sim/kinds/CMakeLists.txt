# hexbench::sim_kinds — scenario files, the kinds of scenario and their registry.
add_library(hexbench_sim_kinds
  compliant_scenarios.cc
  hinge_scenarios.cc
  kinematic_scenarios.cc
  kinematics_report.cc
  positioning_scenarios.cc
  scenario.cc
  scenario_registry.cc)
add_library(hexbench::sim_kinds ALIAS hexbench_sim_kinds)
target_include_directories(hexbench_sim_kinds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexbench_sim_kinds PUBLIC hexbench::sim_rig hexbench::sim_model hexbench::sim_config hexbench::sim_report
  PRIVATE hexbench_warnings)
