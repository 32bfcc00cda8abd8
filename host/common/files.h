#pragma once
/// Whole files in and out: a file read into a string, and a file written atomically (a reader sees
/// the old file or the whole new one, never half of it).

#include <filesystem>
#include <string>

namespace repose {

/// The whole file, or "" when it cannot be read.
std::string ReadWholeFile(const std::filesystem::path& path);

/// Writes `text` to `path` through a temporary file in the same directory and a rename.
/// Throws InputError when it cannot.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace repose
