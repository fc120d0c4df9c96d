# hexbench::sim_model — the compliant hexapod in Simbody: hinge force, platform load, the
# constant model, its workspace and the static solver. Simbody stays private: the public
# header compliant_model.h holds no Simbody type (docs/simbody-traps.md, trap 2).
add_library(hexbench_sim_model
  compensation.cc
  compliant_model.cc
  hinge_force.cc
  linearization.cc
  modal.cc
  platform_load.cc
  static_solver.cc)
add_library(hexbench::sim_model ALIAS hexbench_sim_model)
add_library(hexbench::model ALIAS hexbench_sim_model)  # its name in the installed package
target_include_directories(hexbench_sim_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${HEXBENCH_INCLUDE_DIR}>)
target_link_libraries(hexbench_sim_model PUBLIC hexbench::sim_hexapod PRIVATE SimTKsimbody $<BUILD_INTERFACE:hexbench_warnings>)

# The comparison-only integrators (energy minimizer, damped settling, free vibration, the dense
# Jacobian): for tests and benchmarks, never in the program.
add_library(hexbench_sim_model_comparison model_comparison.cc)
add_library(hexbench::sim_model_comparison ALIAS hexbench_sim_model_comparison)
target_link_libraries(hexbench_sim_model_comparison PUBLIC hexbench::sim_model PRIVATE SimTKsimbody hexbench_warnings)
