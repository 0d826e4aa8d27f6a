#pragma once
// The program's version and the git commit it was configured from (tools/CMakeLists.txt), as
// `handover --version` prints it and traces record it (docs/traces.md).
#include <string>

namespace handover::cli {

// "handover 0.1.0 (git 1a2b3c4)"; "unknown" for a commit when configured outside git.
std::string tool_version();

}  // namespace handover::cli
