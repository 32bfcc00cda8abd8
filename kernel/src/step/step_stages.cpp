// The parallel stages of a step, one block each (the order they run in: step_pipeline.cpp), and
// the dispatch that hands each block of a parallel stage to its function.
#include "step/stage.h"

#include "contact/contact_pass.h"
#include "contact/pair_pass_wide.h"
#include "core/base.h"
#include "step/clump_motion.h"
#include "step/clump_place.h"
#include "step/integrate.h"
#include "step/neighbour_rebuild.h"
#include "step/worldimpl.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

void SphereKickDrift(WorldImpl& w, const WorkBlock& b) {
  w.blockMoved2[b.index] = KickDrift(w.store, 0.5 * w.dt, w.dt, b.sphereBegin, b.sphereEnd);
}

void ClumpKickDrift(WorldImpl& w, const WorkBlock& b) {
  KickClumps(w.clumps, 0.5 * w.dt, b.bodyBegin, b.bodyEnd);
  DriftClumps(w.clumps, w.dt, b.bodyBegin, b.bodyEnd);
}

void ClumpPlace(WorldImpl& w, const WorkBlock& b) {
  w.blockMoved2[b.index] = PlaceClumpSpheres(w.store, w.clumps, !w.plan.rowsAreState, b.sphereBegin, b.sphereEnd);
}

void PairForces(WorldImpl& w, const WorkBlock& b) {
  const PairWorkPlan<cWorkBlocks>& plan = w.pairWork;
  PairList head = PairSegment(w.pairs, plan.SegmentBegin(b.index), plan.headEnd[b.index]);
  if (!w.CrossingInParallel()) {
    ResetForces(w.store, w.SumsStart(), b.sphereBegin, b.sphereEnd);
    return ComputePairForces(w.store, head, w.materials, w.dt, w.features);
  }
  // The block's sums start in their rows and stay there until the step's end (SumsTail) has
  // added the rows of its tail and of the pairs across.
  ComputePairForcesWideInRows(w.store, head, w.materials, w.dt, w.features, w.sphereSums);
  plan.ForRowPieces(plan.rowShare[b.index], plan.rowShare[b.index + 1], [&](std::int64_t from, std::int64_t to) {
    PairList part = PairSegment(w.pairs, from, to);
    PairRows rows = PairRowsSegment(w.crossingRows, from);
    ComputePairResultsWide(w.store, part, w.materials, w.dt, w.features, rows);
  });
}

/// Block k's share of the sums once the pairs have run: on more than one thread (double law) the
/// rows of its segment's tail and of the pairs across, in list order, then every wall's contacts
/// with its spheres, wall by wall. All of it touches the block's spheres only.
void SumsTail(WorldImpl& w, const WorkBlock& b) {
  if (w.CrossingInParallel()) {
    const PairWorkPlan<cWorkBlocks>& plan = w.pairWork;
    const std::int64_t ranges[2][2] = {{plan.headEnd[b.index], plan.segmentEnd[b.index]},
                                       {plan.segmentEnd[cWorkBlocks - 1], plan.segmentEnd[cWorkBlocks]}};
    for (const auto& [from, to] : ranges)
      ScatterPairRows(w.sphereSums, w.pairs.a + from, w.pairs.b + from, to - from,
                      PairRowsSegment(w.crossingRows, from), b.sphereBegin, b.sphereEnd);
  }
  for (int wall = 0; wall < w.walls.count; ++wall)
    ComputeWallForces(w.store, w.walls, w.wallCandidates, w.materials, w.dt, w.features, wall, b.sphereBegin,
                      b.sphereEnd, w.sphereSums, w.blockWallPower[b.index]);
}

void ClumpGather(WorldImpl& w, const WorkBlock& b) {
  GatherClumpForces(w.clumps, w.store, w.sphereSums, w.gravity, b.bodyBegin, b.bodyEnd);
}

/// A sphere scene's end of a step: the sums' tail, then the second half kick by the sums rows
/// (which it restarts) and the next step's first half kick and drift in the same sweep
/// (KickKickDrift: one pass over the spheres and one barrier for three sweeps).
void SphereStepEnd(WorldImpl& w, const WorkBlock& b) {
  SumsTail(w, b);
  w.blockMoved2[b.index] =
      KickKickDrift(w.store, w.sphereSums, w.SumsStart(), 0.5 * w.dt, w.dt, w.plan.rowsAreState, b.sphereBegin, b.sphereEnd);
}

/// A sphere scene's end of a call's last step: the sums' tail and the second half kick alone.
void SphereCallEnd(WorldImpl& w, const WorkBlock& b) {
  SumsTail(w, b);
  if (w.plan.rowsAreState) UnpackKinematicRows(w.store, b.sphereBegin, b.sphereEnd);  // the arrays take over
  KickFromSums(w.store, w.sphereSums, w.SumsStart(), 0.5 * w.dt, b.sphereBegin, b.sphereEnd);
}

/// A clump scene's end of a step: the bodies' forces from their spheres' rows, the second half
/// kick, the next step's first half kick and the drift, in one sweep.
void ClumpStepEnd(WorldImpl& w, const WorkBlock& b) {
  GatherKickKickDriftClumps(w.clumps, w.store, w.sphereSums, w.gravity, w.dt, b.bodyBegin, b.bodyEnd);
}

/// A clump scene's end of a call's last step: the gather and the second half kick, and the
/// block's sphere arrays unpacked from their rows, as a sphere scene's call end does (the gather
/// and the kick read the rows and write the bodies only).
void ClumpCallEnd(WorldImpl& w, const WorkBlock& b) {
  GatherClumpForces(w.clumps, w.store, w.sphereSums, w.gravity, b.bodyBegin, b.bodyEnd);
  KickClumps(w.clumps, 0.5 * w.dt, b.bodyBegin, b.bodyEnd);
  if (w.plan.rowsAreState) UnpackKinematicRows(w.store, b.sphereBegin, b.sphereEnd);
}

}  // namespace

void RunStageBlock(WorldImpl& w, EStage stage, int block) {
  const WorkBlock b{block, w.sphereBlock[block], w.sphereBlock[block + 1], w.bodyBlock[block], w.bodyBlock[block + 1]};
  switch (stage) {
    case EStage::SphereKickDrift: return SphereKickDrift(w, b);
    case EStage::ClumpKickDrift: return ClumpKickDrift(w, b);
    case EStage::ClumpPlace: return ClumpPlace(w, b);
    case EStage::PairForces: return PairForces(w, b);
    case EStage::SumsTail: return SumsTail(w, b);
    case EStage::ClumpGather: return ClumpGather(w, b);
    case EStage::SphereStepEnd: return SphereStepEnd(w, b);
    case EStage::SphereCallEnd: return SphereCallEnd(w, b);
    case EStage::ClumpStepEnd: return ClumpStepEnd(w, b);
    case EStage::ClumpCallEnd: return ClumpCallEnd(w, b);
    case EStage::UnpackRows: return UnpackRowsBlock(w, b);
    case EStage::CountHistory: return CountHistoryBlock(w, b);
    case EStage::CarryHistory: return CarryHistoryBlock(w, b);
    case EStage::PermuteArrays: return PermuteArraysBlock(w, b);
    case EStage::PackRows: return PackRowsBlock(w, b);
    case EStage::FindPairs: return FindPairsBlock(w, b);
    case EStage::PlacePairs: return PlacePairsBlock(w, b);
    case EStage::RebuildTail: return RebuildTailBlock(w, b);
    default: DEM_ASSERT(false && "a stage on the caller has no blocks"); return;
  }
}

const char* StageName(EStage stage) {
  static constexpr const char* cNames[] = {
      "SphereKickDrift", "ClumpKickDrift", "ClumpPlace",     "PairForces",     "SumsTail",
      "ClumpGather",     "SphereStepEnd",  "SphereCallEnd",  "ClumpStepEnd",   "ClumpCallEnd",
      "UnpackRows",      "CountHistory",   "CarryHistory",   "PermuteArrays",  "PackRows",
      "FindPairs",       "PlacePairs",     "RebuildTail",    "Clock",          "Neighbours",
      "PairsInOnePass",  "FloatPairsInOnePass", "PlanPairWork", "CrossingPairs", "StoreSums",
      "WallWork"};
  static_assert(sizeof(cNames) / sizeof(cNames[0]) == static_cast<int>(EStage::WallWork) + 1);
  return cNames[static_cast<int>(stage)];
}

}  // namespace dem
