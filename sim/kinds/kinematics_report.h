// Inverse- and forward-kinematics reports, shared by the command line (hexbench ik, fk) and
// the ik_table scenario.
#pragma once

#include <string>

#include "kinematics/forward_kinematics.h"
#include "kinematics/limits.h"
#include "sim/report/results.h"

namespace hexbench::sim {

/// An empty per-leg table: pose, leg, length, δL, δL1, δL2, leg twist and the bending of both
/// hinges, with tolerances for golden comparison.
ResultTable inverseKinematicsTable(const kinematics::HexapodGeometry& geometry, const std::string& title);

/// Appends the six legs for `pose` (absolute X_BP); rows of legs that violate a limit carry it
/// in their status.
void appendInverseKinematicsRows(ResultTable& table, const kinematics::HexapodGeometry& geometry,
                                 const kinematics::Pose& pose, const std::string& pose_name);

/// The solved pose (absolute and from home) with the solver status; for a failed solve only
/// the status and the reason, never a pose.
ResultTable forwardKinematicsTable(const kinematics::HexapodGeometry& geometry,
                                   const kinematics::ForwardKinematicsResult& result);

}  // namespace hexbench::sim
