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
# The Python module is off by default under the sanitizers: an instrumented extension needs their
# runtime preloaded into the interpreter (docs/python.md).
if(HEXBENCH_SANITIZE OR HEXBENCH_FUZZ)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(HEXBENCH_PYTHON "Build the Python module (pybind11) in build/python" ${python_default})
option(HEXBENCH_FUZZ "Build the libFuzzer targets (clang only; instruments everything with ASan)" OFF)

include(cmake/HexbenchFlags.cmake)
# Where `cmake --install` puts the headers, and what the installed targets include.
set(HEXBENCH_INCLUDE_DIR include/hexbench)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(Simbody REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
# Calibration's least squares (sim/calibration): Levenberg–Marquardt with robust losses and the
# covariance of the estimate, which our own code would do less well.
find_package(Ceres REQUIRED CONFIG)

if(HEXBENCH_PYTHON)
  # Debian's numpy, pytest and matplotlib are installed for Debian's interpreter; a python3 found
  # first on PATH (pyenv, a virtual environment) may have none of them. -DPython_EXECUTABLE=...
  # chooses another.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 REQUIRED CONFIG)
endif()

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
# The libraries go into the Python module (a shared object) as well as the programs: position-
# independent code. (The programs and tests keep the compiler's default.)
foreach(library hexbench_common hexbench_kinematics hexbench_hinge_model hexbench_sim_hexapod hexbench_sim_config
                hexbench_sim_model hexbench_sim_rig hexbench_sim_calibration hexbench_sim_report hexbench_sim_kinds
                hexbench_sim_app)
  set_target_properties(${library} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()
include(cmake/HexbenchInstall.cmake)
