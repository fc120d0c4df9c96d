// Reading a hexapod file's `requirements:` and `references:` sections (requirements.h).
#pragma once

#include "sim/config/requirements.h"
#include "sim/config/yaml_reader.h"

namespace hexbench::sim {

/// The requirements and references `root` (a hexapod file's top-level map) declares; both
/// sections are optional. Problems go to the document.
Requirements readRequirements(YamlDocument& document, YamlMap& root);

}  // namespace hexbench::sim
