#pragma once
/// DIR/checkpoint.bin: everything a run needs to continue where it stopped, bit for bit. A header
/// (format version, the build, a hash of the effective scene, the step), the run loop's own state
/// (RunLoopState) and the world's state image (World::SaveState), with a checksum over all of it.
/// Written atomically (a temporary file, flushed, renamed); read back only into a world made from
/// the same scene, and refused with one line naming the problem otherwise.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "repose/front_spread.h"

namespace dem {
class World;
}

namespace repose {

/// The checkpoint format this build writes and reads.
inline constexpr std::uint32_t cCheckpointVersion = 3;

/// The run loop's state besides the world's: the loop's clock and each observer's part
/// (run_observer.h), by the observer that saves it.
struct RunLoopState {
  std::int64_t restNextCheck = 0;   ///< RestStop
  std::int64_t restQuietSince = -1; ///< RestStop: -1 when no quiet run is under way
  double restLastRms = 0.0;         ///< RestStop (unit: m/s)
  std::int64_t watchdogChecks = 0;  ///< WatchdogGuard
  double stepSeconds = 0.0;         ///< the loop: stepping wall time so far (unit: s)
  double cpuSeconds = 0.0;          ///< the loop: CPU time so far (unit: s)
  double watchdogSeconds = 0.0;     ///< WatchdogGuard (unit: s)
  std::uint64_t traceBytes = 0;     ///< TraceRows: trace.csv's length at the checkpoint (0: no trace)
  std::int64_t lastTraced = -1;     ///< TraceRows: step of the last trace rows
  /// FillReading: the fill, once read (a bit each: mass, height, bulk density; 0 before settle_time).
  std::uint32_t fillRead = 0;
  double fillMassKg = 0.0, fillHeightM = 0.0, fillBulkDensity = 0.0;
  std::int32_t frontCount = 0;      ///< FrontReading: samples taken so far
  double frontTimeS[cFrontSamples] = {};    ///< FrontReading (unit: s)
  double frontRadiusM[cFrontSamples] = {};  ///< FrontReading (unit: m)
};

/// FNV-1a, 64 bits: the scene hash and the checksum.
std::uint64_t Fnv1a64(const void* data, std::size_t bytes, std::uint64_t hash = 0xcbf29ce484222325ull);

/// Whether a checkpoint of build `written` gives this build's bits: the same build, or two
/// deterministic builds (every ISA of them gives the same bits; tests/determinism).
bool SameBits(const std::string& written, const std::string& reading);

/// The checkpoint file of a run: its buffer is sized once, for its world, so that writing one
/// allocates nothing while stepping.
class Checkpoint {
 public:
  Checkpoint(const dem::World& world, const std::string& sceneToml);

  /// Writes DIR/checkpoint.bin atomically. Throws InputError when it cannot.
  void Write(const std::filesystem::path& dir, const dem::World& world, const RunLoopState& loop);

  /// Reads `file` into `world` (made from the same scene) and returns the loop's state. Throws
  /// InputError with one line when the file is missing, truncated or corrupt (checksum), of another
  /// format version, scene (hash) or build, or of another layout.
  RunLoopState Read(const std::filesystem::path& file, dem::World& world);

  /// The checkpoint's buffer, for a reader that has the bytes already (the fuzz target): Load checks
  /// and restores its first `bytes` bytes (more than Bytes(): a file that was too long) as Read does.
  std::vector<std::byte>& Buffer() { return mBuffer; }
  RunLoopState Load(std::size_t bytes, const std::string& name, dem::World& world);

  std::size_t Bytes() const { return mBuffer.size(); }
  double LastWriteSeconds() const { return mLastWriteSeconds; }

 private:
  std::uint64_t mSceneHash = 0;
  std::vector<std::byte> mBuffer;  ///< header + loop state + state image
  double mLastWriteSeconds = 0.0;
};

}  // namespace repose
