# hexbench::common — the standard library only: units (the one conversion table), number
# formatting and parameter errors, configuration errors, whole-file I/O, running a program
# without a shell, the one thread pool (parallelFor), random numbers that do not depend on the C++ library, summary statistics, the paper's figures. Shared by every other target.
add_library(hexbench_common
  config_error.cc
  files.cc
  parallel.cc
  process.cc
  random.cc
  sample_statistics.cc
  sha256.cc
  terminal.cc
  text.cc)
add_library(hexbench::common ALIAS hexbench_common)
target_include_directories(hexbench_common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${HEXBENCH_INCLUDE_DIR}>)
target_link_libraries(hexbench_common PUBLIC Threads::Threads PRIVATE $<BUILD_INTERFACE:hexbench_warnings>)
