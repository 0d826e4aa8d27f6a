#include "tools/version.hpp"

#ifndef HANDOVER_VERSION
#define HANDOVER_VERSION "unknown"
#endif
#ifndef HANDOVER_GIT_COMMIT
#define HANDOVER_GIT_COMMIT "unknown"
#endif

namespace handover::cli {

std::string tool_version() {
  return std::string("handover ") + HANDOVER_VERSION + " (git " + HANDOVER_GIT_COMMIT + ")";
}

}  // namespace handover::cli
