#include "contact/wall_candidates.h"

#include <algorithm>

#include "contact/wall_geometry.h"
#include "store/kinematic_rows.h"

namespace dem {

void LayoutWallCandidates(Arena& arena, int walls, std::int64_t spheres, WallCandidates& outList) {
  outList.walls = walls;
  outList.stride = spheres;
  outList.slots = arena.Allocate<std::int32_t>(static_cast<std::int64_t>(walls) * spheres);
  outList.count = arena.Allocate<std::int64_t>(walls);
  outList.shiftX = arena.Allocate<double>(walls);
  outList.shiftY = arena.Allocate<double>(walls);
  outList.shiftZ = arena.Allocate<double>(walls);
}

void FindWallCandidates(const WallStore& walls, double skin, bool recordContacts, ParticleStore& ioStore,
                        std::int64_t begin, std::int64_t end, WallCandidates& ioList, std::int64_t* outCount) {
  ParticleStore& s = ioStore;
  const double margin = WallCandidates::cMarginSkins * skin;
  for (int w = 0; w < walls.count; ++w) {
    const Wall& wall = walls.walls[w];
    std::int32_t* row = ioList.slots + static_cast<std::int64_t>(w) * ioList.stride + begin;
    std::int64_t listed = 0;
    for (std::int64_t i = begin; i < end; ++i) {
      // From the place rows (x, y, z, R), which are current whenever a step's forces are due.
      const double* const place = s.placeRows + cPlaceRow * i;
      if (WithinReach(wall, V3<double>{place[0], place[1], place[2]}, place[3] + margin)) {
        row[listed++] = static_cast<std::int32_t>(i);
        continue;
      }
      s.wallHistX[w][i] = s.wallHistY[w][i] = s.wallHistZ[w][i] = 0.0;
      if (recordContacts) s.wallOverlap[w][i] = 0.0;
    }
    outCount[w] = listed;
  }
}

void JoinWallCandidates(const WallStore& walls, const std::int64_t* partBegin, const std::int64_t* partCount,
                        int parts, WallCandidates& ioList) {
  for (int w = 0; w < walls.count; ++w) {
    std::int32_t* row = ioList.slots + static_cast<std::int64_t>(w) * ioList.stride;
    std::int64_t listed = 0;
    for (int k = 0; k < parts; ++k) {
      const std::int64_t n = partCount[k * walls.count + w];
      // Part k starts at partBegin[k] >= listed: a move down (or none) within the row.
      if (partBegin[k] != listed) std::copy(row + partBegin[k], row + partBegin[k] + n, row + listed);
      listed += n;
    }
    const Wall& wall = walls.walls[w];
    ioList.count[w] = listed;
    ioList.shiftX[w] = wall.ox, ioList.shiftY[w] = wall.oy, ioList.shiftZ[w] = wall.oz;
  }
}

void RefreshWallCandidates(const WallStore& walls, double skin, bool recordContacts, ParticleStore& ioStore,
                           WallCandidates& ioList) {
  FindWallCandidates(walls, skin, recordContacts, ioStore, 0, ioStore.count, ioList, ioList.count);
  const std::int64_t begin = 0;
  JoinWallCandidates(walls, &begin, ioList.count, 1, ioList);
}

bool WallsShiftedPastHalfSkin(const WallStore& walls, const WallCandidates& list, double skin) {
  for (int w = 0; w < walls.count; ++w) {
    const Wall& wall = walls.walls[w];
    const double dx = wall.ox - list.shiftX[w], dy = wall.oy - list.shiftY[w], dz = wall.oz - list.shiftZ[w];
    if (!(dx * dx + dy * dy + dz * dz <= 0.25 * skin * skin)) return true;
  }
  return false;
}

}  // namespace dem
