#pragma once
/// Host-internal, for the sweep: small text helpers its files share.

#include <filesystem>
#include <string>

namespace repose {

/// printf's %.<digits>g: "7.6", "0.0076", "21.342".
std::string FormatG(double value, int digits);

/// "12.3 s", "4 min 05 s", "1 h 03 min" (unit: s).
std::string FormatDuration(double seconds);

/// The whole file, or "" when it cannot be read.
std::string ReadWholeFile(const std::filesystem::path& path);

}  // namespace repose
