#include "common/files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace repose {

std::string ReadWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  // The temporary sits next to the target so that rename() stays within one file system (atomic).
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(static_cast<long>(getpid()));
  std::FILE* out = std::fopen(temporary.c_str(), "w");
  if (out == nullptr) throw InputError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  const bool closed = std::fclose(out) == 0;
  if (!written || !closed || std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw InputError(path.string() + ": cannot write (" + std::strerror(error) + ")");
  }
}

}  // namespace repose
