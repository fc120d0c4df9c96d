// What the calibration kinds read and write: the measurement file (CSV, units in the header),
// the parameters to identify (`identify:`, the monte_carlo `vary` entries' description with an
// optional `group`), and the builder that writes parameter values into the hexapod description.
//
// The measurement file: a header naming the columns, one measurement per line, blank lines and
// lines starting with # skipped. Columns (a unit of the right kind in each name's suffix):
//   id                        the measurement's name (default "line N")
//   type                      pose | points | push | stiffness | frequency
//   command_x_mm … command_gamma_deg   the commanded pose, a displacement from home (any of the six)
//   command_leg1_mm … command_leg6_mm  or each leg's commanded length change from home (all six)
//   elevation_deg (90), payload (yes | no, yes), temperature_offset_K (0)
//   pose:      x_mm … gamma_deg, the measured pose of the pivot (a displacement from home);
//              sigma_position_um, sigma_rotation_arcsec
//   points:    t1_x_mm, t1_y_mm, t1_z_mm, t2_…: target k's measured position in B (the targets
//              on the platform are the scenario's targets_mm, in C); sigma_position_um
//   push:      force_x_N, force_y_N, force_z_N at point_x_mm, point_y_mm, point_z_mm (in C, default
//              the pivot); dx_um, dy_um, dz_um, the point's measured displacement; sigma_position_um
//   stiffness: force_x_N … as for a push; stiffness_N_per_um along the force, sigma_stiffness_N_per_um
//   frequency: mode (its number from the lowest, or its name as the modes kind gives it),
//              frequency_Hz, sigma_frequency_Hz
// A cell a row's type does not use must be empty.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/calibration/calibration.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {

struct MeasurementFile {
  std::string path, sha256;
  std::vector<calibration::Measurement> rows;
  std::vector<std::string> mode_names;  // per row: the mode's name when given by name, else ""
};

/// The measurement file the parameter `key` of `map` names (relative to the scenario file), each
/// row commanded through `config`'s inverse kinematics; `targets` are the tracker's targets in C.
/// Every problem is said at its line and column; nothing when there was one.
std::optional<MeasurementFile> readMeasurementFile(KindInput& in, YamlMap& map, const std::string& key,
                                                   const std::vector<Eigen::Vector3d>& targets);

/// `targets_mm: [[x, y, z], ...]` (in C), or none.
std::vector<Eigen::Vector3d> readTargets(KindInput& in);

/// The parameters of the list `list_key` (entries as monte_carlo's `vary`, each optionally with
/// `group: each | one`), their priors (mean and standard deviation of each distribution), and the
/// description they are written into.
struct IdentifiedParameters {
  YAML::Node tree;
  std::vector<calibration::Parameter> parameters;
  std::string where;  // FILE:LINE of the list
};
std::optional<IdentifiedParameters> readIdentified(KindInput& in, const std::string& list_key);

/// Writes parameter values p into a copy of `tree` and reads it strictly.
calibration::HexapodBuilder builderOf(const YAML::Node& tree, const std::vector<calibration::Parameter>& parameters,
                                      const std::string& source);
/// The description with parameter values p written in.
YAML::Node treeWith(const YAML::Node& tree, const std::vector<calibration::Parameter>& parameters, const Eigen::VectorXd& p);

/// Measurements as a measurement file (what readMeasurementFile reads), `values` in place of
/// their measured values (stacked as the predictor stacks them) or blank where NaN; poses are
/// written as displacements from `home`.
std::string measurementCsv(const std::vector<calibration::Measurement>& rows, const Eigen::VectorXd& values,
                           const kinematics::Pose& home);

}  // namespace hexbench::sim
