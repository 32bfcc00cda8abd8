#pragma once
// Running the repose binary from a test, the way scripts use it: a scratch directory, the shell
// command with stdout and stderr captured, and small file helpers.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace repose::test {

namespace fs = std::filesystem;

/// A small repose rig for tests that run the binary: a tube of 50 mm x 100 mm, 190 grains of
/// d = 3.8 mm, a lift that ends at 1.4 s; seconds a run in a release build.
inline const std::string cSmallRig =
    " --set repose.d=0.0038 --set repose.scale=0.25 --set repose.cylinder_height=0.4 --set repose.settle_time=0.25"
    " --set simulation.duration=1.4";

/// A fresh directory for one test, removed when the test ends.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) {
    path = fs::temp_directory_path() / ("repose_test_" + std::to_string(getpid()) + "_" + name);
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

inline std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void WriteText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/// The path in single quotes for the shell. Built by appending: GCC 12 warns falsely (-Wrestrict)
/// about "literal" + std::string temporaries.
inline std::string Quote(const fs::path& path) {
  std::string quoted(1, '\'');
  quoted += path.string();
  quoted += '\'';
  return quoted;
}

struct Outcome {
  int exitCode = -1;
  std::string out;
  std::string err;
};

/// Runs `repose <args>` through the shell with stdout and stderr captured in `dir`.
inline Outcome RunRepose(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt";
  const fs::path err = dir / "stderr.txt";
  const std::string command = Quote(REPOSE_BINARY) + " " + args + " >" + Quote(out) + " 2>" + Quote(err);
  const int status = std::system(command.c_str());
  Outcome outcome;
  outcome.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  outcome.out = ReadText(out);
  outcome.err = ReadText(err);
  return outcome;
}

inline std::size_t LineCount(const std::string& text) {
  std::size_t lines = 0;
  for (const char c : text) lines += c == '\n' ? 1 : 0;
  return lines;
}

}  // namespace repose::test
