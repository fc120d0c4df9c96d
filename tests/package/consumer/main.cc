// Uses the installed hexbench: reads a hexapod file, inverts and re-solves the rigid kinematics,
// and solves the compliant model's equilibrium at zenith. Built with the consumer's own flags
// (Release: -DNDEBUG), which the model's headers allow because they hold no Simbody type.
#include <cmath>
#include <cstdio>

#include "kinematics/forward_kinematics.h"
#include "kinematics/inverse_kinematics.h"
#include "sim/config/hexapod_reader.h"
#include "sim/model/compliant_model.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer HEXAPOD.yaml\n");
    return 2;
  }
  const hexbench::sim::HexapodConfig config = hexbench::sim::loadHexapodConfig(argv[1]);
  const hexbench::kinematics::HexapodGeometry geometry = config.geometry();
  hexbench::kinematics::Pose pose = geometry.homePose();
  pose[0] += 1e-3;
  pose[4] += 1e-3;
  const hexbench::kinematics::Vector6d lengths = hexbench::kinematics::legLengths(geometry, pose);
  const auto fk = hexbench::kinematics::solveForwardKinematics(geometry, lengths);
  const double fk_error = fk.converged() ? (fk.pose() - pose).cwiseAbs().maxCoeff() : INFINITY;

  const hexbench::sim::CompliantModel model(config);
  hexbench::sim::ModelWorkspace workspace(model);
  const hexbench::sim::StaticSolution s = workspace.solve(model.motorAngles(pose, true), pose);
  const double sag = s.pose[2] - pose[2];
  std::printf("fk error %.3g m; zenith sag at the pivot %.4f um (%s, %d iterations)\n", fk_error, sag * 1e6,
              s.converged() ? "converged" : "not converged", s.iterations);
  // The 1.2 t payload sags the platform by micrometres, not by nothing and not by millimetres.
  const bool ok = fk_error < 1e-12 && s.converged() && sag < -1e-7 && sag > -1e-4;
  std::printf("consumer: %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
