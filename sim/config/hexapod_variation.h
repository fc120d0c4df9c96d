// Numbers of a hexapod description addressed by key path, for studies that vary them (the
// monte_carlo kind): find them, read their nominal values, write new ones into a copy of the
// description's YAML tree, which the strict reader then checks like any hexapod file.
//
// A key path is the dotted path of a number in the hexapod file, with list positions in
// brackets:
//   hinge.bending_stiffness_Nm_per_rad
//   payload.center_of_mass_mm[z]                          x, y, z: a three-number list's components
//   geometry.joints.base_mm[3][x]                         [n]: the n-th entry, counted from 1
//   legs[3].hinge_platform.bending_stiffness_Nm_per_rad   legs[n]: the entry of leg n (its `leg:` key)
//   geometry.joints.platform_mm[*][*]                     [*]: every entry (every leg, each coordinate)
// legs[n].SECTION.KEY (SECTION actuator, drive, hinge_base or hinge_platform) is the leg's own
// value, or where the leg gives none the shared one (actuator.KEY, drive.KEY, hinge.KEY), which is
// then its nominal value and which writing it gives that leg alone (a `legs` entry is added).
// Paths under geometry.joints on a hexapod given in the symmetric form address the same layout
// written as joints (toJointsForm), so that each joint can be moved on its own.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/config/hexapod_config.h"

namespace hexbench::sim {

/// One number a pattern addresses.
struct AddressedValue {
  std::string path;  // concrete: no [*], leg entries by number, components by x, y, z
  std::string key;   // its last name, whose suffix is the value's unit
  double nominal = 0.0;  // in the key's unit
};

/// The numbers `pattern` addresses in `tree` (a hexapod description), in file order, or why
/// there are none: a key that is not there (naming those that are), a position beyond the list,
/// a path that ends at a list or a map, a value that is not a number.
struct Addressed {
  std::vector<AddressedValue> values;
  std::string problem;  // empty when values were found
};
Addressed addressValues(const YAML::Node& tree, const std::string& pattern);

/// Writes `value` (in the key's unit) at a concrete path of addressValues into `tree`, adding
/// the leg's `legs` entry and section when it has none. An {value, assumption} wrapper keeps its
/// reason.
void writeValue(YAML::Node& tree, const std::string& path, double value);

/// The hexapod `tree` describes with `values` (concrete path, value in the key's unit) written
/// into a copy, read by the strict reader as `name`; its source is `source`. Throws ConfigError
/// with the reader's problems, said in the key paths' terms (legs by number), or
/// kinematics::InvalidGeometry.
HexapodConfig readWithValues(const YAML::Node& tree, const std::vector<std::pair<std::string, double>>& values,
                             const std::string& name, const std::string& source);

/// A reader's name of a key in `tree` ("legs[2].hinge_base.X": the third entry of the legs list)
/// in the key paths' terms ("legs[<its leg number>].hinge_base.X"); any other name as it is.
std::string keyPathOf(const YAML::Node& tree, const std::string& reader_key);

/// A copy of `node` with every alias made a value of its own: a number written once and used
/// twice through a YAML alias is then two numbers, each varied on its own. A fresh tree, which
/// no reader's lookups have touched.
YAML::Node withoutAliases(const YAML::Node& node);

/// Whether `pattern` addresses the joints form (geometry.joints...).
bool addressesJoints(const std::string& pattern);

/// `tree` with its symmetric geometry replaced by the same layout as joints: base_mm and
/// platform_mm from the layout, platform_origin_mm at the platform frame's origin (so that
/// moving a joint does not move the frame the poses are of). The axes are left to their default,
/// horizontal and perpendicular to each leg, which is the symmetric layout's rule: a moved joint
/// turns its leg and the leg's hinges with it, as hinges built into the leg do (explicit axes
/// would no longer be perpendicular to the moved leg, which the reader refuses).
/// geometry.pivot_mm is kept. `config` is the hexapod the tree describes.
YAML::Node toJointsForm(const YAML::Node& tree, const HexapodConfig& config);

}  // namespace hexbench::sim
