// The hinges a hexapod file gives by their geometry: their FEA (hinge_model/fea_hinge.h), once per
// process for each geometry, and kept on disk by its key between runs, so that a suite or a sweep
// meshes and solves each hinge once.
//
// The cache folder: $HEXBENCH_FEA_CACHE, else $XDG_CACHE_HOME/hexbench/fea, else
// ~/.cache/hexbench/fea. Its files are named fea-<SHA-256>.txt and begin with hexbench's mark; a
// file of that name without it is left alone (and the result is not cached).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "hinge_model/fea_hinge.h"
#include "hinge_model/hinge_model.h"

namespace hexbench::sim {

/// A hinge's FEA that failed (the command line exits 4): what failed, where in the hexapod file,
/// and the solver's log tail.
class FeaHingeFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The folder results are cached in (see above).
std::string feaCacheFolder();

/// The FEA of `geometry` in `material` at `level`, the stress at `stop_angle` (rad): computed once
/// per process (concurrent callers of one geometry wait for the first) and cached on disk.
/// Throws hinge::InvalidHinge (the geometry cannot be meshed), hinge::FeaUnavailable and
/// hinge::FeaFailed.
std::shared_ptr<const hinge::FeaHingeResult> feaHinge(const hinge::HingeGeometry& geometry, const hinge::Material& material,
                                                      double stop_angle, int level);

/// The stress model of a hinge given by its geometry, from its FEA: anchored at the stop to the
/// larger of the two bends' peak stresses, the throat's section for the axial stress, and the
/// torsion section modulus the FEA's peak stress under a unit torque gives (τ = σ_vm/√3).
hinge::StressParameters feaStressParameters(const hinge::FeaHingeResult& fea);

/// The FEA's stiffness as the base holds the part, or turned end for end as the platform does.
hinge::HingeStiffness feaStiffness(const hinge::FeaHingeResult& fea, bool platform_side);

/// `like` (its damping, stop, material and pivot drift) with the FEA's stiffness and stress: the
/// part as the base holds it, or turned end for end as the platform does (its first notch toward
/// the platform).
hinge::HingeModel withFea(const hinge::HingeModel& like, const hinge::FeaHingeResult& fea, bool platform_side);

}  // namespace hexbench::sim
