// Tests: tests/sim/config/fea_hinge_config_test.cc.
#include "sim/config/fea_hinges.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <future>
#include <map>
#include <mutex>

namespace hexbench::sim {

std::string feaCacheFolder() {
  if (const char* own = std::getenv("HEXBENCH_FEA_CACHE"); own != nullptr && *own != '\0') return own;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') return std::string(xdg) + "/hexbench/fea";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') return std::string(home) + "/.cache/hexbench/fea";
  return "";
}

std::shared_ptr<const hinge::FeaHingeResult> feaHinge(const hinge::HingeGeometry& geometry, const hinge::Material& material,
                                                      double stop_angle, int level) {
  hinge::FeaSettings settings;
  settings.level = level;
  settings.cache_folder = feaCacheFolder();
  using Result = std::shared_ptr<const hinge::FeaHingeResult>;
  // Keyed by what the solves depend on (without the tools' versions: one process runs one gmsh
  // and one ccx); the stop angle only scales the stress and is applied per caller.
  const std::string key = hinge::feaCacheText(geometry, material, settings, hinge::FeaTools{});
  static std::mutex mutex;
  static std::map<std::string, std::shared_future<Result>> computed;
  std::promise<Result> promise;
  std::shared_future<Result> future;
  bool first = false;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = computed.find(key);
    if (it == computed.end()) {
      future = promise.get_future().share();
      computed.emplace(key, future);
      first = true;
    } else {
      future = it->second;
    }
  }
  if (first) {
    try {
      promise.set_value(std::make_shared<const hinge::FeaHingeResult>(hinge::analyseHinge(geometry, material, stop_angle, settings)));
    } catch (...) {
      // A failure is not kept: the next caller tries again (gmsh may have been installed since).
      promise.set_exception(std::current_exception());
      const std::lock_guard<std::mutex> lock(mutex);
      computed.erase(key);
    }
  }
  Result result = future.get();
  if (result->stop_angle == stop_angle) return result;
  return std::make_shared<const hinge::FeaHingeResult>(hinge::withStopAngle(*result, stop_angle));
}

hinge::StressParameters feaStressParameters(const hinge::FeaHingeResult& fea) {
  hinge::StressParameters stress;
  stress.anchor_angle = fea.stop_angle;
  stress.anchor_stress = std::isfinite(fea.stop_stress_y) ? std::max(fea.stop_stress_x, fea.stop_stress_y) : fea.stop_stress_x;
  stress.anchor_youngs_modulus = fea.material.youngs_modulus;
  stress.throat_area = hinge::hingeSection(fea.geometry, fea.geometry.thinnestAboutX()).area;
  stress.torsion_section_modulus = std::sqrt(3.0) / fea.levels.back().unit_moment_stress(2);
  return stress;
}

hinge::HingeStiffness feaStiffness(const hinge::FeaHingeResult& fea, bool platform_side) {
  return hinge::asHeldAt(hinge::HingeStiffness::fromMatrix(fea.stiffness), platform_side);
}

hinge::HingeModel withFea(const hinge::HingeModel& like, const hinge::FeaHingeResult& fea, bool platform_side) {
  hinge::HingeModelParameters p = like.parameters();
  p.stiffness = feaStiffness(fea, platform_side);
  p.stress = hinge::StressModel(feaStressParameters(fea));
  return hinge::HingeModel(p);
}

}  // namespace hexbench::sim
