#include "common/version.h"

namespace repose {

// REPOSE_VERSION comes from host/CMakeLists.txt (PROJECT_VERSION), so there is one place to bump it.
std::string_view ReposeVersion() { return REPOSE_VERSION; }

}  // namespace repose
