#include "step/neighbour_rebuild.h"

#include <algorithm>

#include "contact/history_carry.h"
#include "contact/sphere_sums.h"
#include "step/worldimpl.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

/// Block k's stretch of the old pair list for saving its history.
void HistoryStretch(const WorldImpl& w, int block, std::int64_t& outBegin, std::int64_t& outEnd) {
  const std::int64_t n = w.pairs.count;
  outBegin = n * block / cWorkBlocks, outEnd = n * (block + 1) / cWorkBlocks;
}

/// Pairs of scratch for each block of a parallel pair search.
std::int64_t ScratchShare(const PairList& l) { return l.capacity / cWorkBlocks; }

}  // namespace

/// Block k's position, velocity and spin arrays from its rows (StepPlan::rowsAreState).
void UnpackRowsBlock(WorldImpl& w, const WorkBlock& b) { UnpackKinematicRows(w.store, b.sphereBegin, b.sphereEnd); }

void CountHistoryBlock(WorldImpl& w, const WorkBlock& b) {
  std::int64_t begin, end;
  HistoryStretch(w, b.index, begin, end);
  CountHistoryPart(w.pairs, begin, end, w.store.count, b.index, w.historyCarry);
}

void CarryHistoryBlock(WorldImpl& w, const WorkBlock& b) {
  std::int64_t begin, end;
  HistoryStretch(w, b.index, begin, end);
  CarryHistoryPart(w.pairs, begin, end, b.index, w.historyCarry);
}

/// A re-sort: block k's part of the history carry (which reads only the old list) and of the
/// arrays' permutation.
void PermuteArraysBlock(WorldImpl& w, const WorkBlock& b) {
  CarryHistoryBlock(w, b);
  auto* scratch = static_cast<std::uint64_t*>(w.permuteScratch) + b.index * w.store.capacity;
  PermuteParticleArrays(w.store, w.cells.order, scratch, b.index, cWorkBlocks);
  if (w.plan.clumps) PermuteClumpArrays(w.clumps, w.bodyOrder, scratch, b.index, cWorkBlocks);
}

/// Block k's kinematic rows after a re-sort (the rows are not permuted), and its sums rows, which
/// hold the next force pass's start of the spheres that were in its slots: restarted for the new
/// ones where that start differs from slot to slot.
void PackRowsBlock(WorldImpl& w, const WorkBlock& b) {
  PackKinematicRows(w.store, b.sphereBegin, b.sphereEnd);
  if (w.SumsStartVaries()) ResetSphereSums(w.store, w.SumsStart(), b.sphereBegin, b.sphereEnd, w.sphereSums);
}

/// Block k searches its range of cells into its share of the scratch and counts its pairs of each
/// segment (PartitionPairs' segments).
void FindPairsBlock(WorldImpl& w, const WorkBlock& b) {
  const PairList& l = w.pairs;
  const std::int64_t share = ScratchShare(l);
  std::int32_t *const first = l.scratchA + b.index * share, *const second = l.scratchB + b.index * share;
  const std::int64_t found = FindPairsInCells(w.cells, w.store.placeRows, w.store.owner, w.skin, w.cellSplit[b.index],
                                              w.cellSplit[b.index + 1], first, second, share);
  w.blockFound[b.index] = found;
  std::int64_t* count = w.blockSegmentAt[b.index];
  std::fill(count, count + cWorkBlocks + 1, 0);
  if (found <= share) CountPairSegments(first, second, found, w.sphereBlock, cWorkBlocks, count);
}

/// Block k copies the pairs it found to their places in the partitioned list.
void PlacePairsBlock(WorldImpl& w, const WorkBlock& b) {
  PairList& l = w.pairs;
  const std::int64_t share = ScratchShare(l);
  CopyPairsToSegments(l.scratchA + b.index * share, l.scratchB + b.index * share, w.blockFound[b.index],
                      w.sphereBlock, cWorkBlocks, w.blockSegmentAt[b.index], l.a, l.b);
}

/// The rest of a rebuild, block k's part: the history of its share of the new pairs, its
/// spheres' reference positions and their walls' candidates (joined afterwards).
void RebuildTailBlock(WorldImpl& w, const WorkBlock& b) {
  const std::int64_t n = w.pairs.count;
  PairList part = PairSegment(w.pairs, n * b.index / cWorkBlocks, n * (b.index + 1) / cWorkBlocks);
  RestoreHistory(part, w.historyCarry);
  ParticleStore& s = w.store;
  for (std::int64_t i = b.sphereBegin; i < b.sphereEnd; ++i)
    s.refX[i] = s.posX[i], s.refY[i] = s.posY[i], s.refZ[i] = s.posZ[i];
  FindWallCandidates(w.walls, w.skin, w.features.recordContacts, s, b.sphereBegin, b.sphereEnd, w.wallCandidates,
                     w.wallPartCount + b.index * w.walls.count);
}

namespace {

/// FindPairs into `pairs` and PartitionPairs (pairSegmentEnd), its cell ranges on every thread;
/// returns the pairs found in all.
std::int64_t FindNeighbourPairs(WorldImpl& w) {
  PairList& pairs = w.pairs;
  const auto serial = [&] {
    const std::int64_t found =
        FindPairs(w.cells, w.store.placeRows, w.store.owner, w.skin, pairs.a, pairs.b, pairs.capacity);
    pairs.count = std::min(found, pairs.capacity);
    PartitionPairs(pairs, w.sphereBlock, cWorkBlocks, w.pairSegmentEnd);
    return found;
  };
  if (w.pool.Threads() == 1) return serial();
  // Cell ranges holding equal parts of the sorted spheres.
  const CellList& cells = w.cells;
  for (int k = 0; k < cWorkBlocks; ++k) {
    const auto sphere = static_cast<std::int32_t>(w.store.count * k / cWorkBlocks);
    w.cellSplit[k] = std::lower_bound(cells.cellStart, cells.cellStart + cells.cellCount, sphere) - cells.cellStart;
  }
  w.cellSplit[cWorkBlocks] = cells.cellCount;
  w.pool.Run(w, EStage::FindPairs);
  const std::int64_t share = ScratchShare(pairs);
  std::int64_t found = 0;
  bool fits = true;
  for (int k = 0; k < cWorkBlocks; ++k) fits &= w.blockFound[k] <= share, found += w.blockFound[k];
  // A list near its capacity goes again in one piece, which also counts the pairs needed.
  if (!fits || found > pairs.capacity) return serial();
  // The serial search's list is the blocks' parts one after the other, so each segment of its
  // partition holds block 0's pairs of that segment, then block 1's, ...: where each block's go.
  std::int64_t at = 0;
  for (int segment = 0; segment <= cWorkBlocks; ++segment) {
    for (int k = 0; k < cWorkBlocks; ++k) {
      const std::int64_t size = w.blockSegmentAt[k][segment];
      w.blockSegmentAt[k][segment] = at;
      at += size;
    }
    w.pairSegmentEnd[segment] = at;
  }
  pairs.count = found;
  w.pool.Run(w, EStage::PlacePairs);
  return found;
}

/// A re-sort into cell order: the store's and the bodies' arrays permuted, the rows packed again
/// and the slots indexed by id.
void Resort(WorldImpl& w) {
  ParticleStore& store = w.store;
  // The bodies follow their first spheres: a block's bodies are then the ones whose spheres it
  // holds, and each thread's clump stages touch little of what the other one has just written.
  // Per-body arithmetic does not depend on the slots, so the bits do not either.
  if (w.plan.clumps) {
    OrderBodiesBySpheres(w.clumps, store, w.cells.order, w.sphereBlock, cWorkBlocks, w.bodyOrder, w.bodyBlock);
    RelabelOwners(store, w.clumps.id);
  }
  w.pool.Run(w, EStage::PermuteArrays);
  w.pool.Run(w, EStage::PackRows);  // the rows are not permuted: packed again from the new slots
  IndexSlotsById(store);
  if (w.plan.clumps) {
    IndexBodySlotsById(w.clumps);
    RelabelOwners(store, w.clumps.slotOf);
  }
  for (std::int64_t k = 0; k < store.count; ++k) w.cells.order[k] = static_cast<std::int32_t>(k);
}

}  // namespace

StepStatus RebuildNeighbours(WorldImpl& w) {
  ParticleStore& store = w.store;
  if (w.plan.rowsAreState) w.pool.Run(w, EStage::UnpackRows);  // the cell list and the re-sort read the arrays
  StepStatus status = BuildCellList(store.posX, store.posY, store.posZ, store.id, store.count, w.cells);
  if (!status.Ok()) return status;
  w.peak.cells = std::max(w.peak.cells, w.cells.cellCount);
  const bool resort = w.rebuilds % w.resortEvery == 0;
  // Saved under the slots the spheres will have (the pair list still holds the old ones).
  BeginSaveHistory(resort ? w.cells.order : nullptr, store.count, w.historyCarry);
  w.pool.Run(w, EStage::CountHistory);
  PlaceHistoryBuckets(store.count, w.historyCarry);
  if (resort) Resort(w);
  else w.pool.Run(w, EStage::CarryHistory);
  ++w.rebuilds;
  const std::int64_t found = FindNeighbourPairs(w);
  w.peak.pairs = std::max(w.peak.pairs, found);
  w.pool.Run(w, EStage::RebuildTail);
  JoinWallCandidates(w.walls, w.sphereBlock, w.wallPartCount, cWorkBlocks, w.wallCandidates);
  if (found > w.pairs.capacity) {
    status.bits |= cStepPairsFull;
    status.needed = found;
  }
  return status;
}

}  // namespace dem
