// Tests: tests/sim/app/runner_test.cc (record.json's versions and revision).
#include "sim/app/build_info.h"

// Tests: tests/sim/app/runner_test.cc (record.json's versions and revision).
#include <Eigen/Core>
// Tests: tests/sim/app/runner_test.cc (record.json's versions and revision).
#include <string>

// Tests: tests/sim/app/runner_test.cc (record.json's versions and revision).
#include "hexbench_revision.h"  // generated at build time: HEXBENCH_VERSION, HEXBENCH_GIT_REVISION
// Tests: tests/sim/app/runner_test.cc (record.json's versions and revision).
#include "sim/report/plot.h"

namespace hexbench::sim {
namespace {

std::string cxxLibrary() {
#if defined(_LIBCPP_VERSION)
  return "libc++ " + std::to_string(_LIBCPP_VERSION);
#elif defined(_GLIBCXX_RELEASE)
  return "libstdc++ " + std::to_string(_GLIBCXX_RELEASE) + " (" + std::to_string(__GLIBCXX__) + ")";
#else
  return "unknown";
#endif
}

}  // namespace

std::string hexbenchVersion() { return HEXBENCH_VERSION; }
std::string gitRevision() { return HEXBENCH_GIT_REVISION; }

Json versionsJson() {
  return {{"hexbench", hexbenchVersion()},
          {"git_revision", gitRevision()},
          {"dirty", gitRevision().size() > 6 && gitRevision().compare(gitRevision().size() - 6, 6, "-dirty") == 0},
          {"compiler", __VERSION__},
          {"cxx_standard_library", cxxLibrary()},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)},
          {"yaml_cpp", HEXBENCH_YAML_CPP_VERSION},
          {"simbody", HEXBENCH_SIMBODY_VERSION},
          {"nlohmann_json", HEXBENCH_NLOHMANN_JSON_VERSION},
          {"gnuplot", gnuplotVersion()}};
}

}  // namespace hexbench::sim
