#pragma once
/// DIR/trace.csv: every body's state at fixed intervals (docs/design.md section 6), for verification
/// scripts. Columns t,body,x,y,z,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz; angular velocity in the world frame,
/// the quaternion body-to-world. Numbers are written so that they read back to the same double.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

namespace dem {
class World;
}

namespace repose {

class TraceWriter {
 public:
  /// Creates the file and writes the header. Throws InputError when it cannot.
  explicit TraceWriter(const std::filesystem::path& path);
  /// Resumes the file of an earlier run at its first `bytes` bytes (what it held at a checkpoint):
  /// cuts what came after and appends from there. Throws InputError when it cannot.
  TraceWriter(const std::filesystem::path& path, std::uint64_t bytes);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  /// One row per body at world.Time(). Flushes at most every cFlushSeconds of wall time, so that an
  /// interrupted or crashed run keeps almost everything it traced without a write per row.
  void Write(const dem::World& world);

  /// Flushes and returns the file's length (for a checkpoint). Throws InputError when it cannot.
  std::uint64_t FlushedBytes();

  static constexpr double cFlushSeconds = 0.2;

 private:
  std::FILE* mFile;
  std::string mPath;
  std::string mLine;
  std::chrono::steady_clock::time_point mLastFlush;
};

}  // namespace repose
