#pragma once
/// The program's version, from the CMake project version.

#include <string_view>

namespace repose {

/// e.g. "0.1.0".
std::string_view ReposeVersion();

}  // namespace repose
