// Reading a hexapod description from YAML (scenarios/hexapod.yaml).
//
// Units are in the key names; the struct holds SI. Loading is strict: see yaml_reader.h.
#pragma once

#include <string>

#include "sim/config/hexapod_config.h"
#include "sim/config/yaml_reader.h"

namespace hexbench::sim {

/// Reads `path`. Throws ConfigError listing every problem in the file.
HexapodConfig loadHexapodConfig(const std::string& path);

/// Reads a hexapod description from a map of an already parsed document and reports its
/// unknown keys. Problems are added to the document; the result is meaningful only when the
/// document has none.
HexapodConfig readHexapodConfig(YamlDocument& document, YamlMap& map);

}  // namespace hexbench::sim
