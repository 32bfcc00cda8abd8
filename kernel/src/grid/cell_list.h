#pragma once
/// The sorted cell list: spheres sorted by the linear key of their cell, cells as runs of equal
/// keys, and pairs found from neighbouring runs. The grid spans the bounding box of the spheres at
/// each build, so it follows grains wherever they roll on an infinite floor; only occupied cells
/// are stored, so a sparse spread costs nothing but key bits.

#include <cstdint>

#include "dem/step_status.h"
#include "memory/arena.h"

namespace dem {

struct CellList {
  double cellSize = 0.0;  ///< at least the largest pair cutoff (unit: m)
  double minX = 0, minY = 0, minZ = 0;
  std::int64_t nx = 0, ny = 0, nz = 0;
  std::int64_t capacitySpheres = 0;
  std::int64_t capacityCells = 0;

  std::int64_t sphereCount = 0;
  std::int32_t* order = nullptr;        ///< sorted position -> store slot
  std::uint64_t* sphereKey = nullptr;   ///< key of the cell at each sorted position
  std::int64_t cellCount = 0;
  std::uint64_t* cellKey = nullptr;     ///< ascending
  std::int32_t* cellStart = nullptr;    ///< cellCount + 1 entries: run of sorted positions

  std::uint64_t* scratchKeys = nullptr;
  std::int32_t* scratchValues = nullptr;
};

void LayoutCellList(Arena& arena, std::int64_t spheres, std::int64_t cells, CellList& outList);

/// Sorts `count` spheres by cell. Fails with ParticleLeftDomain (naming the sphere by `ids`) when
/// a position is not finite or the spread exceeds 2^20 cells along an axis, and with CellsFull.
StepStatus BuildCellList(const double* posX, const double* posY, const double* posZ,
                         const std::int32_t* ids, std::int64_t count, CellList& ioList);

/// Writes every pair (a, b) of store slots with |x_a - x_b| < r_a + r_b + skin into outA/outB
/// (the first `capacity`), in a fixed order; returns how many there are in all. `placeRows` holds
/// x, y, z, R of each slot, four doubles per slot, 32-byte aligned (ParticleStore::placeRows,
/// PackKinematicRows). With `owner` (clump scenes), spheres of the same body are never paired.
std::int64_t FindPairs(const CellList& list, const double* placeRows, const std::int32_t* owner, double skin,
                       std::int32_t* outA, std::int32_t* outB, std::int64_t capacity);

/// The pairs FindPairs finds from the cells [firstCell, endCell), in its order: the lists of
/// consecutive cell ranges, joined in range order, are FindPairs' list.
std::int64_t FindPairsInCells(const CellList& list, const double* placeRows, const std::int32_t* owner, double skin,
                              std::int64_t firstCell, std::int64_t endCell, std::int32_t* outA, std::int32_t* outB,
                              std::int64_t capacity);

}  // namespace dem
