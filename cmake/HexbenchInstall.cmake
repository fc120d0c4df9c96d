# `cmake --install`: hexbench as a CMake package. find_package(hexbench) gives
#   hexbench::kinematics  the rigid kinematics (Eigen, public)
#   hexbench::model       the compliant model (Simbody private: its headers name no Simbody type)
#   hexbench::config      reading hexapod files (yaml-cpp)
# and what they stand on (hexbench::common, hexbench::hinge_model, hexbench::hexapod). The
# libraries are static; the Simbody and yaml-cpp they link come from the consumer's
# find_dependency in hexbenchConfig.cmake. Headers go to include/hexbench, included as our own
# sources include them ("kinematics/inverse_kinematics.h").
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(package_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/hexbench)
set(exported hexbench_common hexbench_kinematics hexbench_hinge_model hexbench_sim_hexapod hexbench_sim_config
             hexbench_sim_model)
set_target_properties(hexbench_sim_hexapod PROPERTIES EXPORT_NAME hexapod)
set_target_properties(hexbench_sim_config PROPERTIES EXPORT_NAME config)
set_target_properties(hexbench_sim_model PROPERTIES EXPORT_NAME model)
set_target_properties(hexbench_common PROPERTIES EXPORT_NAME common)
set_target_properties(hexbench_kinematics PROPERTIES EXPORT_NAME kinematics)
set_target_properties(hexbench_hinge_model PROPERTIES EXPORT_NAME hinge_model)
install(TARGETS ${exported} EXPORT hexbenchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(EXPORT hexbenchTargets NAMESPACE hexbench:: DESTINATION ${package_cmake_dir} COMPONENT development)

# The public headers: every header of the exported layers but the model's Simbody internals.
foreach(dir common kinematics hinge_model sim/config)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${HEXBENCH_INCLUDE_DIR}/${dir} COMPONENT development
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/sim/model/compliant_model.h ${PROJECT_SOURCE_DIR}/sim/model/compensation.h
              ${PROJECT_SOURCE_DIR}/sim/model/modal.h
        DESTINATION ${HEXBENCH_INCLUDE_DIR}/sim/model COMPONENT development)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hexbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/hexbenchConfig.cmake INSTALL_DESTINATION ${package_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/hexbenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/hexbenchConfig.cmake ${PROJECT_BINARY_DIR}/package/hexbenchConfigVersion.cmake
        DESTINATION ${package_cmake_dir} COMPONENT development)
