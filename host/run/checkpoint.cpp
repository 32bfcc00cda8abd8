// The checkpoint file (checkpoint.h). Layout, little-endian as the machine writes it:
//
//   Header       magic "REPOSECK", format version, build (BuildConfigString, 96 bytes, zero
//                padded), scene hash, step, bytes of what follows, checksum
//   RunLoopState the run loop's own state
//   image        World::SaveState
//
// The checksum is FNV-1a over the whole file with the checksum field zero, so a flipped byte
// anywhere, header included, is found before anything is restored.

#include "run/checkpoint.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <unistd.h>

#include "common/input_error.h"
#include "dem/scene_desc.h"
#include "dem/world.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

constexpr char cMagic[8] = {'R', 'E', 'P', 'O', 'S', 'E', 'C', 'K'};
constexpr std::size_t cBuildBytes = 96;

struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t headerBytes;
  char build[cBuildBytes];
  std::uint64_t sceneHash;
  std::int64_t step;
  std::uint64_t bodyBytes;  ///< RunLoopState + image
  std::uint64_t checksum;
};

std::string BuildOf(const Header& h) { return std::string(h.build, strnlen(h.build, cBuildBytes)); }

std::uint64_t Checksum(std::vector<std::byte>& file) {
  Header h;
  std::memcpy(&h, file.data(), sizeof h);
  const std::uint64_t stored = h.checksum;
  h.checksum = 0;
  std::memcpy(file.data(), &h, sizeof h);
  const std::uint64_t sum = Fnv1a64(file.data(), file.size());
  h.checksum = stored;
  std::memcpy(file.data(), &h, sizeof h);
  return sum;
}

}  // namespace

std::uint64_t Fnv1a64(const void* data, std::size_t bytes, std::uint64_t hash) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < bytes; ++k) hash = (hash ^ p[k]) * 0x100000001b3ull;
  return hash;
}

bool SameBits(const std::string& written, const std::string& reading) {
  if (written == reading) return true;
  const auto deterministic = [](const std::string& b) {
    return b.find("deterministic=on") != std::string::npos && b.find("fp-contract=off") != std::string::npos;
  };
  return deterministic(written) && deterministic(reading);
}

Checkpoint::Checkpoint(const dem::World& world, const std::string& sceneToml)
    : mSceneHash(Fnv1a64(sceneToml.data(), sceneToml.size())),
      mBuffer(sizeof(Header) + sizeof(RunLoopState) + world.StateBytes()) {}

void Checkpoint::Write(const fs::path& dir, const dem::World& world, const RunLoopState& loop) {
  const auto start = std::chrono::steady_clock::now();
  Header h{};
  std::memcpy(h.magic, cMagic, sizeof cMagic);
  h.version = cCheckpointVersion;
  h.headerBytes = sizeof(Header);
  std::strncpy(h.build, dem::BuildConfigString(), cBuildBytes - 1);
  h.sceneHash = mSceneHash;
  h.step = world.StepCount();
  h.bodyBytes = mBuffer.size() - sizeof(Header);
  std::memcpy(mBuffer.data(), &h, sizeof h);
  std::memcpy(mBuffer.data() + sizeof h, &loop, sizeof loop);
  world.SaveState(mBuffer.data() + sizeof h + sizeof loop, mBuffer.size() - sizeof h - sizeof loop);
  h.checksum = Checksum(mBuffer);
  std::memcpy(mBuffer.data(), &h, sizeof h);

  // A temporary file, flushed to the disk, then renamed over the old one: a crash mid-write leaves
  // the last good checkpoint.
  const fs::path path = dir / "checkpoint.bin", temporary = dir / "checkpoint.bin.tmp";
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  bool ok = out != nullptr && std::fwrite(mBuffer.data(), 1, mBuffer.size(), out) == mBuffer.size();
  ok = out != nullptr && std::fflush(out) == 0 && ok;
  ok = out != nullptr && fsync(fileno(out)) == 0 && ok;
  if (out != nullptr) ok = std::fclose(out) == 0 && ok;
  std::error_code error;
  if (ok) fs::rename(temporary, path, error);
  if (!ok || error) {
    fs::remove(temporary, error);
    throw InputError(path.string() + ": cannot write the checkpoint");
  }
  mLastWriteSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

RunLoopState Checkpoint::Read(const fs::path& file, dem::World& world) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name + ": no checkpoint to resume from");
  // Into the checkpoint's own buffer (sized at setup), one byte more to see a file that is too long.
  std::vector<std::byte>& bytes = mBuffer;
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  std::size_t got = static_cast<std::size_t>(in.gcount());
  if (got == bytes.size() && in.peek() != std::char_traits<char>::eof()) ++got;
  return Load(got, name, world);
}

RunLoopState Checkpoint::Load(std::size_t got, const std::string& name, dem::World& world) {
  std::vector<std::byte>& bytes = mBuffer;
  const bool longer = got > bytes.size();
  if (longer) got = bytes.size();
  Header h{};
  if (got < sizeof h) throw InputError(name + ": truncated (" + std::to_string(got) + " bytes, less than its header)");
  std::memcpy(&h, bytes.data(), sizeof h);
  if (std::memcmp(h.magic, cMagic, sizeof cMagic) != 0) throw InputError(name + ": not a repose checkpoint");
  if (h.version != cCheckpointVersion) {
    throw InputError(name + ": checkpoint format version " + std::to_string(h.version) + "; this build reads version " +
                     std::to_string(cCheckpointVersion));
  }
  if (h.headerBytes != sizeof h || h.bodyBytes != mBuffer.size() - sizeof h) {
    throw InputError(name + ": of another layout (" + std::to_string(h.bodyBytes + h.headerBytes) + " bytes; this scene's is " +
                     std::to_string(mBuffer.size()) + "): another scene, capacity or build");
  }
  if (longer) throw InputError(name + ": longer than this scene's checkpoint (" + std::to_string(bytes.size()) + " bytes)");
  if (got != bytes.size()) {
    throw InputError(name + ": truncated (" + std::to_string(got) + " bytes of " + std::to_string(bytes.size()) + ")");
  }
  if (Checksum(bytes) != h.checksum) throw InputError(name + ": corrupt (the checksum does not match)");
  if (h.sceneHash != mSceneHash) {
    throw InputError(name + ": a checkpoint of another scene (its scene hash differs from DIR/scene.toml's)");
  }
  if (!SameBits(BuildOf(h), dem::BuildConfigString())) {
    throw InputError(name + ": written by the build \"" + BuildOf(h) + "\", whose bits differ from this build's (\"" +
                     dem::BuildConfigString() + "\")");
  }
  RunLoopState loop;
  std::memcpy(&loop, bytes.data() + sizeof h, sizeof loop);
  try {
    world.RestoreState(bytes.data() + sizeof h + sizeof loop, bytes.size() - sizeof h - sizeof loop);
  } catch (const dem::SceneError& error) {
    throw InputError(name + ": " + error.what());
  }
  return loop;
}

}  // namespace repose
