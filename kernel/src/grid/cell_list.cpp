// The sorted cell list.
//
// Data flow: positions -> cell coordinates relative to the bounding box -> linear key
// (iy * nz + iz) * nx + ix -> stable radix sort -> runs of equal keys (cells). Because the key is
// linear, the three cells ix-1 .. ix+1 of any neighbouring row are adjacent in the sorted cell
// array, so each neighbouring row is one contiguous run of spheres.
//
// Pairs use a half shell: a cell pairs with itself, with its +x neighbour, and with the rows
// (dy, dz) = (0, +1), (+1, -1), (+1, 0), (+1, +1). Every row key grows with the cell key, so one
// forward-only cursor per row replaces any search. The output order depends only on the sorted
// order, which depends only on positions and (for ties) the previous order: deterministic.
#include "grid/cell_list.h"

#include <bit>
#include <cmath>

#include "grid/radix_sort.h"
#include "simd/simd.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

/// Largest number of cells along an axis; 3 x 21 bits keep the linear key inside 64 bits.
constexpr double cMaxCellsPerAxis = 1 << 20;

StepStatus LeftDomain(std::int64_t slot, const double* posX, const double* posY, const double* posZ,
                      const std::int32_t* ids) {
  StepStatus status;
  status.bits = cStepParticleLeftDomain;
  status.body = ids[slot];
  status.where = {posX[slot], posY[slot], posZ[slot]};
  return status;
}

}  // namespace

void LayoutCellList(Arena& arena, std::int64_t spheres, std::int64_t cells, CellList& outList) {
  outList.capacitySpheres = spheres;
  outList.capacityCells = cells;
  outList.order = arena.Allocate<std::int32_t>(spheres);
  outList.sphereKey = arena.Allocate<std::uint64_t>(spheres);
  outList.cellKey = arena.Allocate<std::uint64_t>(cells + 1);
  outList.cellStart = arena.Allocate<std::int32_t>(cells + 1);
  outList.scratchKeys = arena.Allocate<std::uint64_t>(spheres);
  outList.scratchValues = arena.Allocate<std::int32_t>(spheres);
}

StepStatus BuildCellList(const double* posX, const double* posY, const double* posZ,
                         const std::int32_t* ids, std::int64_t count, CellList& ioList) {
  CellList& list = ioList;
  list.sphereCount = count;
  list.cellCount = 0;
  if (count == 0) return {};

  double lo[3] = {posX[0], posY[0], posZ[0]};
  double hi[3] = {posX[0], posY[0], posZ[0]};
  std::int64_t extreme = 0;
  double extremeAbs = 0.0;
  for (std::int64_t i = 0; i < count; ++i) {
    const double p[3] = {posX[i], posY[i], posZ[i]};
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(p[a])) return LeftDomain(i, posX, posY, posZ, ids);
      lo[a] = std::fmin(lo[a], p[a]);
      hi[a] = std::fmax(hi[a], p[a]);
      if (std::fabs(p[a]) > extremeAbs) extremeAbs = std::fabs(p[a]), extreme = i;
    }
  }
  const double inv = 1.0 / list.cellSize;
  for (int a = 0; a < 3; ++a) {
    if ((hi[a] - lo[a]) * inv >= cMaxCellsPerAxis) return LeftDomain(extreme, posX, posY, posZ, ids);
  }
  list.minX = lo[0], list.minY = lo[1], list.minZ = lo[2];
  list.nx = static_cast<std::int64_t>((hi[0] - lo[0]) * inv) + 1;
  list.ny = static_cast<std::int64_t>((hi[1] - lo[1]) * inv) + 1;
  list.nz = static_cast<std::int64_t>((hi[2] - lo[2]) * inv) + 1;

  for (std::int64_t i = 0; i < count; ++i) {
    const auto ix = static_cast<std::uint64_t>((posX[i] - lo[0]) * inv);
    const auto iy = static_cast<std::uint64_t>((posY[i] - lo[1]) * inv);
    const auto iz = static_cast<std::uint64_t>((posZ[i] - lo[2]) * inv);
    list.sphereKey[i] = (iy * static_cast<std::uint64_t>(list.nz) + iz) * static_cast<std::uint64_t>(list.nx) + ix;
    list.order[i] = static_cast<std::int32_t>(i);
  }
  RadixSortPairs(list.sphereKey, list.order, count, list.scratchKeys, list.scratchValues);

  std::int64_t cells = 0;
  for (std::int64_t k = 0; k < count; ++k) {
    if (k == 0 || list.sphereKey[k] != list.sphereKey[k - 1]) {
      if (cells < list.capacityCells) {
        list.cellKey[cells] = list.sphereKey[k];
        list.cellStart[cells] = static_cast<std::int32_t>(k);
      }
      ++cells;
    }
  }
  if (cells > list.capacityCells) {
    StepStatus status;
    status.bits = cStepCellsFull;
    status.needed = cells;
    list.cellCount = 0;
    return status;
  }
  list.cellCount = cells;
  list.cellStart[cells] = static_cast<std::int32_t>(count);
  list.cellKey[cells] = ~std::uint64_t{0};  // sentinel: stops every row cursor
  return {};
}

namespace {

template <bool kClumps>
std::int64_t FindPairsOf(const CellList& list, const double* placeRows, const std::int32_t* owner, double skin,
                         std::int64_t firstCell, std::int64_t endCell, std::int32_t* outA, std::int32_t* outB,
                         std::int64_t capacity) {
  std::int64_t found = 0;
  const auto nx = static_cast<std::uint64_t>(list.nx);
  const auto nz = static_cast<std::uint64_t>(list.nz);
  constexpr int cRows = 4;
  constexpr int cRowDy[cRows] = {0, 1, 1, 1};
  constexpr int cRowDz[cRows] = {1, -1, 0, 1};
  // Every row a cell searches starts past the cell's own key, so no cursor needs a cell before
  // the first one.
  std::int64_t cursor[cRows] = {firstCell, firstCell, firstCell, firstCell};
  const DoubleW skinW(skin);

  // The sphere at sorted position ka against those at [otherBegin, otherEnd), in that order,
  // cLanes at a time: the scalar test's expressions in every lane (so the same pairs), no
  // branch on its outcome, and the pairs found kept in lane order by compressed stores.
  auto pairWithOne = [&](std::int32_t ka, std::int32_t otherBegin, std::int32_t otherEnd) {
    const std::int32_t a = list.order[ka];
    const double* const placeA = placeRows + cPlaceRow * a;
    const DoubleW ax(placeA[0]), ay(placeA[1]), az(placeA[2]), ra(placeA[3]);
    const IntW slotA(a);
    for (std::int32_t kb = otherBegin; kb < otherEnd; kb += cLanes) {
      const int lanes = otherEnd - kb < cLanes ? otherEnd - kb : cLanes;
      alignas(64) std::int32_t slot[cLanes];  // lanes past the run repeat its first sphere
      for (int k = 0; k < cLanes; ++k) slot[k] = list.order[kb + (k < lanes ? k : 0)];
      DoubleW placeB[4];
      LoadRowColumns4(placeRows, cPlaceRow, slot, placeB);
      const DoubleW dx = placeB[0] - ax, dy = placeB[1] - ay, dz = placeB[2] - az;
      const DoubleW reach = ra + placeB[3] + skinW;
      unsigned within = MaskBitsW((dx * dx + dy * dy + dz * dz < reach * reach) & TailMaskW(lanes));
      if constexpr (kClumps) {
        // Spheres of one rigid body never touch.
        for (unsigned bits = within; bits != 0; bits &= bits - 1)
          if (const int k = std::countr_zero(bits); owner[slot[k]] == owner[a]) within &= ~(1u << k);
      }
      if (found + cLanes <= capacity) {
        CompressStoreIntW(outA + found, slotA, within);
        CompressStoreIntW(outB + found, LoadIntW(slot), within);
      } else {
        std::int64_t at = found;
        for (unsigned bits = within; bits != 0; bits &= bits - 1, ++at)
          if (at < capacity) outA[at] = a, outB[at] = slot[std::countr_zero(bits)];
      }
      found += std::popcount(within);
    }
  };
  auto pairWithRun = [&](std::int32_t begin, std::int32_t end, std::int32_t otherBegin,
                         std::int32_t otherEnd) {
    for (std::int32_t ka = begin; ka < end; ++ka) pairWithOne(ka, otherBegin, otherEnd);
  };

  for (std::int64_t c = firstCell; c < endCell; ++c) {
    const std::uint64_t key = list.cellKey[c];
    const std::uint64_t ix = key % nx;
    const std::uint64_t iz = (key / nx) % nz;
    const std::uint64_t iy = key / nx / nz;
    const std::int32_t begin = list.cellStart[c], end = list.cellStart[c + 1];

    for (std::int32_t ka = begin; ka < end; ++ka) pairWithOne(ka, ka + 1, end);
    if (ix + 1 < nx && list.cellKey[c + 1] == key + 1)
      pairWithRun(begin, end, list.cellStart[c + 1], list.cellStart[c + 2]);

    for (int r = 0; r < cRows; ++r) {
      const std::int64_t rowY = static_cast<std::int64_t>(iy) + cRowDy[r];
      const std::int64_t rowZ = static_cast<std::int64_t>(iz) + cRowDz[r];
      if (rowY >= list.ny || rowZ < 0 || rowZ >= list.nz) continue;
      const std::uint64_t rowBase = (static_cast<std::uint64_t>(rowY) * nz + static_cast<std::uint64_t>(rowZ)) * nx;
      const std::uint64_t first = rowBase + (ix > 0 ? ix - 1 : 0);
      const std::uint64_t last = rowBase + (ix + 1 < nx ? ix + 1 : ix);
      std::int64_t& at = cursor[r];
      while (list.cellKey[at] < first) ++at;
      std::int64_t stop = at;
      while (list.cellKey[stop] <= last) ++stop;
      if (stop > at) pairWithRun(begin, end, list.cellStart[at], list.cellStart[stop]);
    }
  }
  return found;
}

}  // namespace

std::int64_t FindPairs(const CellList& list, const double* placeRows, const std::int32_t* owner, double skin,
                       std::int32_t* outA, std::int32_t* outB, std::int64_t capacity) {
  return FindPairsInCells(list, placeRows, owner, skin, 0, list.cellCount, outA, outB, capacity);
}

std::int64_t FindPairsInCells(const CellList& list, const double* placeRows, const std::int32_t* owner, double skin,
                              std::int64_t firstCell, std::int64_t endCell, std::int32_t* outA, std::int32_t* outB,
                              std::int64_t capacity) {
  return owner != nullptr
             ? FindPairsOf<true>(list, placeRows, owner, skin, firstCell, endCell, outA, outB, capacity)
             : FindPairsOf<false>(list, placeRows, owner, skin, firstCell, endCell, outA, outB, capacity);
}

}  // namespace dem
