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

/// Reads `path`. Throws ConfigError listing every problem in the file.
HexapodConfig loadHexapodConfig(const std::string& path);

/// Reads a hexapod description from a map of an already parsed document and reports its
/// unknown keys. Problems are added to the document; the result is meaningful only when the
/// document has none.
HexapodConfig readHexapodConfig(YamlDocument& document, YamlMap& map);

}  // namespace hexbench::sim
