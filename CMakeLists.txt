cmake_minimum_required(VERSION 3.25)
project(hexbench VERSION 0.1.0 LANGUAGES CXX)

# Release is the default: the benchmarks and the scenario suite are meant to be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HEXBENCH_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXBENCH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HEXBENCH_WERROR "Treat compiler warnings as errors" OFF)
option(HEXBENCH_FUZZ "Build the libFuzzer targets (clang only; instruments everything with ASan)" OFF)

include(cmake/HexbenchFlags.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(Simbody REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
# Calibration's least squares (sim/calibration): Levenberg–Marquardt with robust losses and the
# covariance of the estimate, which our own code would do less well.
find_package(Ceres REQUIRED CONFIG)

enable_testing()
find_package(GTest REQUIRED CONFIG)
include(GoogleTest)
if(HEXBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
endif()

add_subdirectory(common)
add_subdirectory(kinematics)
add_subdirectory(hinge_model)
add_subdirectory(sim)
add_subdirectory(tests)
