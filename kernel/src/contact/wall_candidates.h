#pragma once
/// Per wall, the sphere slots that may touch it until the next refresh, so the wall pass visits
/// those instead of every sphere (a sphere in a heap touches a wall only at the heap's border).
///
/// Why a listed-out sphere cannot touch: the list holds every sphere within R + cMarginSkins x
/// skin of the wall. A refresh follows every neighbour rebuild, and between rebuilds each centre
/// stays within skin/2 of its reference, so it moves at most one skin after any refresh; the
/// world refreshes again whenever a wall has shifted by skin/2 since the last one. A centre's
/// distance to a wall changes by at most its own move plus the wall's shift, so a sphere outside
/// the list stays more than R + skin/2 away. A refresh zeroes the wall history (and recorded
/// overlap) of the spheres it leaves out, which is what the full pass would write for them, and
/// the listed slots are kept in ascending order: the wall pass adds the same forces in the same
/// order, so the bits do not change.

#include <cstdint>

#include "memory/arena.h"
#include "store/particle_store.h"
#include "store/wall_store.h"

namespace dem {

struct WallCandidates {
  static constexpr double cMarginSkins = 2.0;  ///< reach beyond R, in skins (1.5 needed)
  int walls = 0;
  std::int64_t stride = 0;           ///< sphere capacity: row length
  std::int32_t* slots = nullptr;     ///< walls x stride; row w ascending
  std::int64_t* count = nullptr;     ///< per wall
  double* shiftX = nullptr;          ///< per wall: its displacement at the last refresh (unit: m)
  double* shiftY = nullptr;
  double* shiftZ = nullptr;
};

void LayoutWallCandidates(Arena& arena, int walls, std::int64_t spheres, WallCandidates& outList);

/// Rebuilds every wall's list from the current positions (call after the store is permuted).
void RefreshWallCandidates(const WallStore& walls, double skin, bool recordContacts, ParticleStore& ioStore,
                           WallCandidates& ioList);

/// RefreshWallCandidates in parts that can run at the same time: the candidates among the slots
/// [begin, end), listed in each wall's row from position `begin` on, outCount[w] of them (and the
/// history of the others zeroed)...
void FindWallCandidates(const WallStore& walls, double skin, bool recordContacts, ParticleStore& ioStore,
                        std::int64_t begin, std::int64_t end, WallCandidates& ioList, std::int64_t* outCount);
/// ... then the parts joined in slot order: part k began at slot partBegin[k] and found
/// partCount[k * walls + w] for wall w.
void JoinWallCandidates(const WallStore& walls, const std::int64_t* partBegin, const std::int64_t* partCount,
                        int parts, WallCandidates& ioList);

/// Whether some wall has shifted by more than skin/2 since the last refresh.
bool WallsShiftedPastHalfSkin(const WallStore& walls, const WallCandidates& list, double skin);

}  // namespace dem
