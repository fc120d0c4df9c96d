# hexbench::hinge_model — Eigen only: one flexure hinge, completely.
add_library(hexbench_hinge_model
  hinge_model.cc
  hinge_stiffness.cc
  hinge_stress.cc
  material.cc
  mechanical_stop.cc
  notch_design.cc
  fea_files.cc
  fea_hinge.cc
  hinge_geometry.cc
  notch_flexure.cc
  pivot.cc
  warping_torsion.cc)
add_library(hexbench::hinge_model ALIAS hexbench_hinge_model)
target_include_directories(hexbench_hinge_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${HEXBENCH_INCLUDE_DIR}>)
target_link_libraries(hexbench_hinge_model PUBLIC hexbench::common Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:hexbench_warnings>)
