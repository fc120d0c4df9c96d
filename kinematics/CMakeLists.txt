# hexbench::kinematics — Eigen only; builds and tests without Simbody.
add_library(hexbench_kinematics
  forward_kinematics.cc
  geometry.cc
  inverse_kinematics.cc
  jacobian.cc
  limits.cc
  mobility.cc
  pose.cc
  stiffness.cc)
add_library(hexbench::kinematics ALIAS hexbench_kinematics)
target_include_directories(hexbench_kinematics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${HEXBENCH_INCLUDE_DIR}>)
target_link_libraries(hexbench_kinematics PUBLIC hexbench::common Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:hexbench_warnings>)
