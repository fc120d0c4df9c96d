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

}  // namespace hexbench::sim
