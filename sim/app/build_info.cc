#include "sim/app/build_info.h"

#include <Eigen/Core>

#include "hexbench_revision.h"  // generated at build time: HEXBENCH_VERSION, HEXBENCH_GIT_REVISION
#include "sim/report/plot.h"

namespace hexbench::sim {

std::string hexbenchVersion() { return HEXBENCH_VERSION; }
std::string gitRevision() { return HEXBENCH_GIT_REVISION; }

Json versionsJson() {
  return {{"hexbench", hexbenchVersion()},
          {"git_revision", gitRevision()},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)},
          {"yaml_cpp", HEXBENCH_YAML_CPP_VERSION},
          {"simbody", HEXBENCH_SIMBODY_VERSION},
          {"nlohmann_json", HEXBENCH_NLOHMANN_JSON_VERSION},
          {"gnuplot", gnuplotVersion()}};
}

}  // namespace hexbench::sim
