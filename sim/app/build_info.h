// What this program is: its version, the revision it was built from, and the versions of the
// libraries it was built with, for every record it writes.
#pragma once

#include <string>

#include "sim/report/record.h"

namespace hexbench::sim {

std::string hexbenchVersion();
/// The git revision of the source tree at build time, "-dirty" when it had uncommitted
/// changes, "unknown" outside a git checkout.
std::string gitRevision();
/// hexbench, git_revision (with "dirty" as a flag of its own), the compiler, the C++ library and
/// the dependency versions, as the record's "versions" object.
Json versionsJson();

}  // namespace hexbench::sim
