#pragma once
/// The world's state: every store and list, carved from the one block in World::Create, and the
/// lists of stages its steps run (stage.h). Its jobs live in their own files: the setup
/// (world_setup.h), the neighbour rebuild (neighbour_rebuild.h), the step's stages
/// (step_stages.cpp) and their order (step_pipeline.h); World's methods read it (world.cpp).

#include <cstdint>

#include "contact/contact_pass.h"
#include "contact/history_carry.h"
#include "contact/material_table.h"
#include "contact/pair_list.h"
#include "contact/pair_results.h"
#include "dem/capacity.h"
#include "dem/scene_desc.h"
#include "dem/step_status.h"
#include "grid/cell_list.h"
#include "store/clump_store.h"
#include "store/particle_store.h"
#include "store/wall_store.h"
#include "step/pair_work.h"
#include "step/worker_pool.h"

namespace dem {

class WorldImpl {
 public:
  ParticleStore store;
  ClumpStore clumps;       ///< empty unless the scene has clumps (plan.clumps)
  WallStore walls;
  WallCandidates wallCandidates;
  MaterialTable materials;
  CellList cells;
  PairList pairs;
  HistoryCarry historyCarry;  ///< scratch of a rebuild (history_carry.h)
  void* permuteScratch = nullptr;  ///< store capacity x 8 bytes per work block
  std::int64_t* wallPartCount = nullptr;  ///< a rebuild's candidates per work block and wall (scratch)
  std::int32_t* bodyOrder = nullptr;  ///< clump scenes: the bodies' order of the next re-sort

  /// Threads and the fixed partition of the work (see worker_pool.h): slots and bodies in
  /// cWorkBlocks contiguous blocks, the pair list in one segment per block plus the pairs across.
  WorkerPool pool;
  std::int64_t sphereBlock[cWorkBlocks + 1] = {};
  std::int64_t bodyBlock[cWorkBlocks + 1] = {};
  std::int64_t pairSegmentEnd[cWorkBlocks + 1] = {};
  /// Scenes of more than one thread with the double law: the rows of the pairs each step's plan
  /// does not add directly (pair_work.h), indexed by pair; empty otherwise.
  PairRows crossingRows;
  /// The pair pass's sums in rows (double law). Outside a force pass they hold the next force
  /// pass's start (SumsStart), so no pass resets them: whatever takes a pass's sums restarts them
  /// (KickFromSums, GatherClumpForces, the StoreSums stage), and so do the three things that put
  /// other spheres in the slots: the setup, a re-sort where the start differs from slot to slot
  /// (SumsStartVaries) and RestoreState. Scratch, not state.
  SphereSums sphereSums;
  PairWorkPlan<cWorkBlocks> pairWork;  ///< this step's, from pairSegmentEnd (not state: any thread count)
  double blockMoved2[cWorkBlocks] = {};
  /// Each block's sum of F . v_wall over its spheres' contacts with the moving walls, this step's
  /// force pass (scratch: the WallWork stage takes it and restarts it).
  double blockWallPower[cWorkBlocks] = {};
  /// The moving walls' work on the spheres since Create (World::WallWork) and the power of the last
  /// force pass, which the next step's trapezoid starts from. Scalars of the state image, not read
  /// by the step: they change no bits of the motion.
  double wallWork = 0.0;   ///< (unit: J)
  double wallPower = 0.0;  ///< (unit: W)
  /// A rebuild on more than one thread: each block's range of cells and the pairs it found.
  std::int64_t cellSplit[cWorkBlocks + 1] = {};
  std::int64_t blockFound[cWorkBlocks] = {};
  /// A parallel pair search's pairs of each block in each segment, then where they go (scratch).
  std::int64_t blockSegmentAt[cWorkBlocks][cWorkBlocks + 1] = {};

  ContactFeatures features;
  Vec3 gravity;
  double dt = 0.0;
  double skin = 0.0;
  double time = 0.0;
  std::int64_t steps = 0;
  std::int64_t bodyCount = 0;
  int resortEvery = 1;
  std::int64_t rebuilds = 0;
  std::size_t arenaBytes = 0;
  /// The block's bytes [stateBegin, stateEnd) hold every array of the state (SaveState), the same
  /// layout for any thread count.
  std::size_t stateBegin = 0, stateEnd = 0;
  PeakUsage peak;

  /// The kind of this scene's steps and their stages, chosen once when it is set up: the kind by
  /// the layout (LayoutWorld), the stages by PlanSteps.
  StepPlan plan;

  /// Pair segment k < cWorkBlocks (pairs inside block k) or cWorkBlocks (pairs across blocks).
  PairList PairSegmentOf(int segment) const {
    return PairSegment(pairs, segment == 0 ? 0 : pairSegmentEnd[segment - 1], pairSegmentEnd[segment]);
  }
  /// Where each step's sums of a sphere start: m g, or zero in a clump scene (a sphere's mass is
  /// its body's there, so gravity goes onto the bodies).
  Vec3 SumsStart() const { return plan.clumps ? Vec3{0.0, 0.0, 0.0} : gravity; }
  /// Whether that start differs from slot to slot (spheres of unequal masses), so that a re-sort
  /// must restart the sums rows for the spheres' new slots.
  bool SumsStartVaries() const { return !plan.clumps && !features.alikeSpheres; }
  /// Whether pairs run on every thread through rows (crossingRows): the pairs across blocks, and
  /// the balance of the blocks' own pairs.
  bool CrossingInParallel() const { return crossingRows.capacity > 0 && pool.Threads() > 1; }
  /// Stable id of the body that owns the sphere in `slot`.
  std::int64_t BodyIdOfSlot(std::int32_t slot) const {
    return plan.clumps ? clumps.id[store.owner[slot]] : store.id[slot];
  }
};

}  // namespace dem
