# Unit tests (GoogleTest through CTest) and benchmark programs (Google Benchmark: CTest runs each
# once with --smoke, tests/bench/CMakeLists.txt; ./dev.sh bench checks their timings).
function(hexbench_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main hexbench_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE HEXBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

hexbench_add_test(common_test
  SOURCES
    common/parallel_test.cc
    common/process_test.cc
    common/random_test.cc
    common/sample_statistics_test.cc
    common/sha256_test.cc
    common/text_test.cc
  LIBS hexbench::common GTest::gmock)

hexbench_add_test(kinematics_test
  SOURCES
    kinematics/forward_kinematics_test.cc
    kinematics/geometry_test.cc
    kinematics/inverse_kinematics_test.cc
    kinematics/jacobian_test.cc
    kinematics/limits_test.cc
    kinematics/mobility_test.cc
    kinematics/pose_test.cc
    kinematics/stiffness_test.cc
  LIBS hexbench::kinematics GTest::gmock)

hexbench_add_test(hinge_model_test
  SOURCES
    hinge_model/closed_forms_fea_test.cc
    hinge_model/fea_files_test.cc
    hinge_model/hinge_geometry_test.cc
    hinge_model/hinge_model_test.cc
    hinge_model/hinge_stiffness_test.cc
    hinge_model/notch_test.cc
  LIBS hexbench::hinge_model GTest::gmock)

# The hinge FEA runs gmsh and ccx (minutes of CPU): a program of its own, labelled fea.
hexbench_add_test(fea_test
  SOURCES
    hinge_model/fea_hinge_test.cc
  LIBS hexbench::hinge_model GTest::gmock)

add_subdirectory(sim)
if(HEXBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()
if(HEXBENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(HEXBENCH_PYTHON)
  add_subdirectory(python)
endif()
# The consumer is built without the sanitizers, so it cannot link their instrumented libraries.
if(NOT HEXBENCH_SANITIZE AND NOT HEXBENCH_FUZZ)
  add_subdirectory(package)
endif()
