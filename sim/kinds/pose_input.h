// Poses as scenario files write them (a displacement from home, units in the keys) and the
// units the result tables report pose coordinates in.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "kinematics/geometry.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {

/// The six pose coordinates as YAML keys, with their units.
inline constexpr std::array<const char*, 6> kPoseKeys{"x_mm", "y_mm", "z_mm", "alpha_deg", "beta_deg", "gamma_deg"};

// A pose coordinate's unit as scenario files give it (mm, deg): units::poseAxisInputUnit; a pose
// error's as the tables report it (µm, arcsec): units::poseAxisUnit.

struct NamedPose {
  std::string name;
  kinematics::Pose offset = kinematics::Pose::Zero();  // from home, SI
};

/// A pose given as its displacement from home; every coordinate defaults to 0. With `named`,
/// the map also holds a `name`. Finishes the map.
NamedPose readPose(YamlMap& map, bool named);

/// The cells of one CSV line, with the column each starts at (1-based), trimmed of blanks.
std::vector<std::pair<std::string, int>> csvCells(const std::string& line);
/// A position in a data file (1-based line and column) as a problem's mark.
YAML::Mark markAt(int line, int column);

/// Poses from a CSV file, as a telescope's pointing model exports them: a header line naming
/// the columns, one pose per line after it, each a displacement from home. Columns: `name`
/// (optional) and any of x, y, z, alpha, beta, gamma with a unit the key table knows (x_mm,
/// y_um, alpha_deg, beta_arcsec, gamma_rad, ...), an axis without a column at 0; blank lines and
/// lines starting with # are skipped. Every problem goes to `document` at the file's line and
/// column, the column's name as the key. At most `max_poses` poses. With `geometry`, a pose
/// outside its limits is a problem at its line.
std::vector<NamedPose> readPoseCsv(YamlDocument& document, const std::string& path, std::size_t max_poses,
                                   const kinematics::HexapodGeometry* geometry = nullptr);

/// The helix of eq. 14 at t in [0, 1], as a displacement from home: x = −2 cos(2πt), y =
/// 2 sin(2πt), z = 20t/7 (mm), no rotation (the helix kind, and the moves kind's helix trajectory).
kinematics::Vector6d helixOffset(double t);

/// A kind's optional `pose` parameter (a displacement from home, checked to be reachable); home
/// when it is absent.
NamedPose readOptionalPose(KindInput& input);

/// The pose as the record writes it (the keys of readPose).
Json poseJson(const NamedPose& pose);

/// A pose outside the stroke or the hinge stop is a user error at the place it is written.
void requireReachable(KindInput& input, const YamlMap& map, const kinematics::HexapodGeometry& geometry,
                      const kinematics::Pose& pose);

}  // namespace hexbench::sim
