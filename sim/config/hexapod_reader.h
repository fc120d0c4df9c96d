// Reading a hexapod description from YAML (scenarios/hexapod.yaml).
//
// Units are in the key names; the struct holds SI. Loading is strict: see yaml_reader.h.
#pragma once

#include <string>

#include "sim/config/hexapod_config.h"
#include "sim/config/yaml_reader.h"

namespace hexbench::sim {

/// The largest stiffness a hexapod file may give (the smallest is any positive value): bounds
/// that catch a value off by many orders of magnitude without excluding any real hexapod. The
/// compliant model is tested across the whole range (tests/sim/model/convergence_test.cc).
inline constexpr double kMaxStiffness_N_per_m = 1e13;              // hinge axial and shear, actuator
inline constexpr double kMaxRotationalStiffness_Nm_per_rad = 1e9;  // hinge bending, torsion, stop

/// The ranges of a real hinge, which the hexapod file and the studies of hinges share.
inline const Range kHingeStiffnessRange_N_per_m =
    Range::physical(1e4, kMaxStiffness_N_per_m, "a flexure hinge or a leg between 10 N/mm and 1e13 N/m");
inline const Range kRotationalStiffnessRange_Nm_per_rad =
    Range::physical(1e-2, kMaxRotationalStiffness_Nm_per_rad, "a flexure's or a servo's between 0.01 and 1e9 N m/rad");
inline const Range kStopAngleRange_deg = Range::physical(0.01, 30.0, "a flexure's stop between 0.01 and 30 deg");
/// The ranges of a commanded move (Table 3's kinds and studies).
inline const Range kMoveRange_mm = Range::physical(1e-4, 1e3, "a move between 0.1 um and 1 m");
inline const Range kTiltRange_deg = Range::physical(1e-6, 45.0, "a tilt between 1e-6 and 45 deg");
inline const Range kPushRange_N = Range::physical(1e-3, 1e7, "a push between 1 mN and 10 MN");

/// Reads `path`. Throws ConfigError listing every problem in the file.
HexapodConfig loadHexapodConfig(const std::string& path);

/// Reads a hexapod description from a map of an already parsed document and reports its
/// unknown keys. Problems are added to the document; the result is meaningful only when the
/// document has none.
HexapodConfig readHexapodConfig(YamlDocument& document, YamlMap& map);

}  // namespace hexbench::sim
