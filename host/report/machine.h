#pragma once
/// The machine a report was made on, for every report that gives times.

#include <string>

namespace repose {

/// "<model name> (<n> logical cores)" from /proc/cpuinfo; "unknown CPU" when it cannot be read.
std::string MachineDescription();

}  // namespace repose
