// World::SaveState / RestoreState: the state image of a checkpoint.
//
// The image is a small header, the world's scalars (VisitScalars: the counters of the stores and
// lists, the cell grid's frame, the time and step count, the work partition of the pair list) and
// the block's bytes [stateBegin, stateEnd), which hold every array of the state: positions,
// velocities, forces of the last step (velocity Verlet continues from them), orientations, the
// pair list with its tangential history, the wall histories and candidates, the walls' motion,
// the cell list, the clump template table (written at setup only: a world of the same scene holds
// the same bytes). A world made from the same scene and capacity carves the same layout, whatever
// its thread count (the thread-only crossing rows and the step's scratch lie past stateEnd), so
// the bytes go back where they came from. The few tables of pointers inside that range (the
// store's per-wall history tables and its list of permuted arrays) point into the block they
// were made in: they are kept from the receiving world, not copied.

#include <cstring>

#include "contact/sphere_sums.h"
#include "dem/world.h"
#include "step/worldimpl.h"

namespace dem {

namespace {

constexpr std::uint64_t cStateMagic = 0x31455441'54534D44ull;  // "DMSTATE1", little-endian

struct ImageHeader {
  std::uint64_t magic = cStateMagic;
  std::uint64_t scalarBytes = 0;
  std::uint64_t stateBegin = 0;
  std::uint64_t stateEnd = 0;
};

/// Every scalar of the state, in one fixed order, for both directions.
template <class Impl, class F>
void VisitScalars(Impl& w, F&& f) {
  f(w.store.count), f(w.store.permutedCount), f(w.clumps.count);
  f(w.cells.cellSize), f(w.cells.minX), f(w.cells.minY), f(w.cells.minZ), f(w.cells.nx), f(w.cells.ny), f(w.cells.nz);
  f(w.cells.sphereCount), f(w.cells.cellCount);
  f(w.pairs.count);
  f(w.sphereBlock), f(w.bodyBlock), f(w.pairSegmentEnd), f(w.cellSplit), f(w.blockFound), f(w.blockMoved2);
  f(w.dt), f(w.skin), f(w.time), f(w.steps), f(w.bodyCount), f(w.rebuilds), f(w.peak.pairs), f(w.peak.cells);
  f(w.wallWork), f(w.wallPower);
}

std::size_t ScalarBytes(const WorldImpl& w) {
  std::size_t bytes = 0;
  VisitScalars(w, [&](const auto& field) { bytes += sizeof(field); });
  return bytes;
}

/// A range of the block [begin, end) that RestoreState keeps from the receiving world.
struct Kept {
  std::size_t begin = 0, end = 0;
};

/// The pointer tables inside the state range, ascending (the store carves them in this order).
int PointerTables(const WorldImpl& w, const std::byte* base, Kept* out) {
  const ParticleStore& s = w.store;
  int n = 0;
  const auto add = [&](const void* table, std::size_t bytes) {
    if (table == nullptr || bytes == 0) return;
    const auto begin = static_cast<std::size_t>(static_cast<const std::byte*>(table) - base);
    out[n++] = {begin, begin + bytes};
  };
  add(s.permuted, static_cast<std::size_t>(s.permutedCount) * sizeof(PermutedArray));
  const std::size_t wallTable = static_cast<std::size_t>(s.wallCount) * sizeof(double*);
  for (double** const table : {s.wallHistX, s.wallHistY, s.wallHistZ, s.wallOverlap, s.wallNormalForce, s.wallTangentialForce})
    add(table, wallTable);
  return n;
}

}  // namespace

std::size_t World::StateBytes() const {
  const WorldImpl& w = *mImpl;
  return sizeof(ImageHeader) + ScalarBytes(w) + (w.stateEnd - w.stateBegin);
}

void World::SaveState(void* out, std::size_t bytes) const {
  const WorldImpl& w = *mImpl;
  if (out == nullptr || bytes < StateBytes()) {
    throw SceneError("SaveState: the buffer holds " + std::to_string(bytes) + " bytes; the state needs " +
                     std::to_string(StateBytes()));
  }
  auto* at = static_cast<std::byte*>(out);
  ImageHeader header;
  header.scalarBytes = ScalarBytes(w);
  header.stateBegin = w.stateBegin;
  header.stateEnd = w.stateEnd;
  std::memcpy(at, &header, sizeof header);
  at += sizeof header;
  VisitScalars(w, [&](const auto& field) {
    std::memcpy(at, &field, sizeof field);
    at += sizeof field;
  });
  std::memcpy(at, reinterpret_cast<const std::byte*>(this) + w.stateBegin, w.stateEnd - w.stateBegin);
}

void World::RestoreState(const void* image, std::size_t bytes) {
  WorldImpl& w = *mImpl;
  ImageHeader header;
  if (image == nullptr || bytes < sizeof header) throw SceneError("RestoreState: the image is shorter than its header");
  std::memcpy(&header, image, sizeof header);
  if (header.magic != cStateMagic) throw SceneError("RestoreState: not a state image of this kernel (magic)");
  if (header.scalarBytes != ScalarBytes(w) || header.stateBegin != w.stateBegin || header.stateEnd != w.stateEnd) {
    throw SceneError("RestoreState: the image is of another layout (state bytes " +
                     std::to_string(header.stateEnd - header.stateBegin) + ", this world's " +
                     std::to_string(w.stateEnd - w.stateBegin) + "): another scene, capacity or build");
  }
  if (bytes != StateBytes()) {
    throw SceneError("RestoreState: the image has " + std::to_string(bytes) + " bytes; this world's state has " +
                     std::to_string(StateBytes()));
  }
  const auto* at = static_cast<const std::byte*>(image) + sizeof header;
  VisitScalars(w, [&](auto& field) {
    std::memcpy(&field, at, sizeof field);
    at += sizeof field;
  });
  // The arrays, around the pointer tables, which stay this block's. The World is the block's first
  // object (World::Create), and stateBegin counts from the block's start.
  auto* base = reinterpret_cast<std::byte*>(this);
  Kept kept[8];
  const int tables = PointerTables(w, base, kept);
  std::size_t from = w.stateBegin;
  for (int k = 0; k <= tables; ++k) {
    const std::size_t to = k < tables ? kept[k].begin : w.stateEnd;
    std::memcpy(base + from, at + (from - w.stateBegin), to - from);
    if (k < tables) from = kept[k].end;
  }
  // The sums rows are scratch, not state: restarted for the restored spheres (WorldImpl::sphereSums).
  ResetSphereSums(w.store, w.SumsStart(), 0, w.store.count, w.sphereSums);
}

}  // namespace dem
