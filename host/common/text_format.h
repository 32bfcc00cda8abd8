#pragma once
/// Host-internal, for the sweep: small text helpers its files share.

#include <cstdio>
#include <string>

namespace repose {

/// printf's %.<digits>g: "7.6", "0.0076", "21.342".
std::string FormatG(double value, int digits);

/// printf's `format` (one double): "%.3f", "%+.2f".
std::string Format(const char* format, double value);

/// "12.3 s", "4 min 05 s", "1 h 03 min" (unit: s).
std::string FormatDuration(double seconds);

/// Writes `line` and a newline and flushes: each goes out at once, even into a pipe or a log,
/// since they are a batch's progress.
void SayLine(std::FILE* out, const std::string& line);

}  // namespace repose
