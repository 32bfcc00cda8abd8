#pragma once
/// The stages of a step and of a neighbour rebuild. A parallel stage runs over the cWorkBlocks
/// fixed work blocks, each block through the stage's own typed function, and ends at a barrier
/// named by it (WorkerPool::Run); a stage on the caller runs on the calling thread alone, between
/// two barriers. A scene's steps run lists of them (StepPlan), chosen once at World::Create
/// (step_pipeline.h).

#include <cstdint>

#include "core/base.h"

namespace dem {

class WorldImpl;

enum class EStage : std::uint8_t {
  // Parallel, a step's (step_stages.cpp):
  SphereKickDrift,  ///< a call's first half kick and drift of the spheres
  ClumpKickDrift,   ///< a call's first half kick and drift of the bodies
  ClumpPlace,       ///< the clumps' spheres from their bodies' poses, and their moves
  PairForces,       ///< each block's sums started and its head of pairs; on rows, its share of the rows
  SumsTail,         ///< each block's pair rows scattered onto its spheres, then the walls' contacts
  ClumpGather,      ///< the bodies' sums from their spheres' rows
  SphereStepEnd,    ///< SumsTail, the second half kick and the next step's first half kick and drift
  SphereCallEnd,    ///< SumsTail and the second half kick of a call's last step
  ClumpStepEnd,     ///< the gather, the second half kick and the next step's first half kick and drift
  ClumpCallEnd,     ///< the gather and the second half kick of a call's last step
  // Parallel, a rebuild's (neighbour_rebuild.cpp):
  UnpackRows,       ///< the spheres' arrays from their kinematic rows
  CountHistory,     ///< the old pairs' history counted into the carry's buckets
  CarryHistory,     ///< the old pairs' history saved (no re-sort)
  PermuteArrays,    ///< the history saved and the store's arrays permuted into cell order
  PackRows,         ///< the kinematic rows from the permuted arrays, and the sums rows restarted
  FindPairs,        ///< each block's range of cells searched for pairs
  PlacePairs,       ///< each block's pairs copied to their segments
  RebuildTail,      ///< the new pairs' history, the reference positions and the wall candidates
  // On the caller (step_pipeline.cpp):
  Clock,            ///< the largest move of the blocks, the step count and time, the walls moved
  Neighbours,       ///< the rebuild when a sphere moved half the skin, else the wall candidates refreshed
  PairsInOnePass,   ///< one thread, the double law: every pair in list order onto the sums rows
  FloatPairsInOnePass,  ///< one thread, the float law: every pair onto the store's sums, then into the rows
  PlanPairWork,     ///< each block's share of the pairs (PairWorkPlan)
  CrossingPairs,    ///< the float law on more threads: the pairs across blocks, then the sums into the rows
  StoreSums,        ///< the store's sums from their rows, restarted (a sphere scene's first half kick reads them)
  WallWork,         ///< the moving walls' power and work of the step
};

/// The first stage that runs on the caller: the ones before it run over the work blocks.
inline constexpr EStage cFirstCallerStage = EStage::Clock;
inline constexpr bool RunsOnBlocks(EStage stage) { return stage < cFirstCallerStage; }

/// A stage's name, for the barriers' traces and the checks of the lists.
const char* StageName(EStage stage);

/// One work block of a parallel stage: its index and the sphere slots and bodies it owns.
struct WorkBlock {
  int index = 0;
  std::int64_t sphereBegin = 0, sphereEnd = 0;
  std::int64_t bodyBegin = 0, bodyEnd = 0;
};

/// Runs parallel stage `stage` on block `block` of `world` (what the workers call).
void RunStageBlock(WorldImpl& world, EStage stage, int block);

/// A fixed list of at most N stages, run in order.
template <int N>
struct StageList {
  EStage stages[N] = {};
  std::uint8_t count = 0;

  void Add(EStage stage) {
    DEM_ASSERT(count < N);
    stages[count++] = stage;
  }
  const EStage* begin() const { return stages; }
  const EStage* end() const { return stages + count; }
};

/// The stages of one scene's steps, and the two facts of its kind that choose them and that the
/// stages read. Small (25 bytes): the plan fits in the room the arena's alignment leaves after the
/// world's other members.
struct StepPlan {
  /// The bodies are clumps: a ClumpStore moves them, and their spheres are placed from their poses.
  bool clumps = false;
  /// The sphere-sphere law is the double one, whose passes read the spheres' kinematics from their
  /// rows only: within a call the rows are the spheres' state. The sweeps between two steps (the
  /// sphere kicks and drift, a clump scene's placement) write the rows alone, and the store's
  /// position, velocity and spin arrays (read by the rebuild, the host and checkpoints) are
  /// unpacked from them at a rebuild and for the call's end (a sphere scene's last half kick takes
  /// the arrays).
  bool rowsAreState = false;
  /// The forces of the state World::Create builds, after its first neighbour list.
  StageList<7> firstForces;
  /// A call's first half kick and drift.
  EStage callStart = EStage::SphereKickDrift;
  /// A step after its first half kick and drift, up to its second half kick.
  StageList<7> forces;
  /// A step's end when the call goes on (with the next step's first half kick and drift), and at
  /// the call's last step (the second half kick alone: the state between calls).
  StageList<2> stepEnd, callEnd;
};

}  // namespace dem
