# hexbench::sim_kinds — scenario files, the kinds of scenario (one unit each, or one per small
# family) and their registry.
add_library(hexbench_sim_kinds
  compensation_table.cc
  elevation_sweep.cc
  helix.cc
  hinge_sweep.cc
  ik_table.cc
  key_figures.cc
  kinematics_report.cc
  lateral_stiffness.cc
  modes.cc
  monte_carlo.cc
  monte_carlo_plots.cc
  calibration.cc
  calibration_input.cc
  key_distributions.cc
  monte_carlo_reader.cc
  monte_carlo_study.cc
  notch_design.cc
  pose_input.cc
  positioning.cc
  registry.cc
  scenario.cc
  stiffness.cc
  moves.cc
  table3_moves.cc
  workspace.cc)
add_library(hexbench::sim_kinds ALIAS hexbench_sim_kinds)
target_include_directories(hexbench_sim_kinds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexbench_sim_kinds PUBLIC hexbench::sim_calibration hexbench::sim_rig hexbench::sim_model hexbench::sim_config hexbench::sim_report
  nlohmann_json::nlohmann_json PRIVATE hexbench_warnings)
# calibration.cc writes the build into the calibrated hexapod file it makes.
add_dependencies(hexbench_sim_kinds hexbench_build_info)
target_include_directories(hexbench_sim_kinds PRIVATE ${PROJECT_BINARY_DIR}/sim/app/generated)
