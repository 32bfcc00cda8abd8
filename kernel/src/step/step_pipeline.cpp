// The order of a step, as the lists of stages each scene runs, and the stages on the caller.
//
// One step (velocity Verlet, forces once per step):
//   kick h = dt/2  ->  drift dt (and the kinematic rows the force passes load, in the same sweep)
//   ->  move walls to t + dt  ->  rebuild neighbours if any sphere moved more than skin/2 since
//   the last build (or else refresh the wall candidates if a wall moved skin/2 since their last
//   refresh)  ->  forces (each sphere's sums start at m g in its sums row, the pairs and then the
//   walls add onto it)  ->  kick h = dt/2.
// Within one World::Step(count) the second half kick of a step and the first of the next take the
// same sums, so they go in one sweep with the drift (KickKickDrift; the bits of separate sweeps),
// and the walls, the pair rows' scatter and that sweep run block by block in one stage
// (SphereStepEnd); the call's last step ends with the second half kick alone (SphereCallEnd),
// which gives the store its sums. In a scene of the double law the sweeps between steps write the
// kinematic rows alone (the spheres' state within a call, StepPlan::rowsAreState); the rebuild and
// the call's end unpack the arrays. A clump scene's step end gathers its bodies' sums, kicks them
// twice and drifts them in one sweep (ClumpStepEnd); the spheres are placed in the next step's
// first stage (ClumpPlace). Nothing here allocates: every array is carved in Create.
//
// Threads: every parallel stage runs over cWorkBlocks fixed blocks (sphere slots, bodies, pair
// segments), whatever the thread count. Pairs inside one block touch only that block's spheres, so
// blocks run at the same time; the pairs across blocks then run on the caller, in list order
// (CrossingPairs), or (more than one thread, double law) into per-pair rows that each block adds
// onto its own spheres in list order (pair_results.h), computed in equal shares together with the
// tails of the larger blocks' pairs (pair_work.h). Each sphere's sums are therefore taken in one
// fixed order (its block's pairs, the crossing pairs, the walls), and one thread gives the same
// bits as two. Each block adds the walls' contacts with its own spheres, wall by wall.
#include "step/step_pipeline.h"

#include "contact/contact_pass.h"
#include "contact/pair_pass_wide.h"
#include "core/base.h"
#include "step/integrate.h"
#include "step/lane_loop.h"
#include "step/neighbour_rebuild.h"
#include "step/worldimpl.h"

namespace dem {

namespace {

/// The pair forces of a force pass into the sums rows (the walls follow in SumsTail).
void AddPairStages(const WorldImpl& w, StageList<7>& ioList) {
  if (w.pool.Threads() == 1) {
    // The segments and then the pairs across are the whole list in its order: one pass.
    ioList.Add(w.features.floatPairs ? EStage::FloatPairsInOnePass : EStage::PairsInOnePass);
    return;
  }
  ioList.Add(EStage::PlanPairWork);
  ioList.Add(EStage::PairForces);
  if (!w.CrossingInParallel()) ioList.Add(EStage::CrossingPairs);
}

}  // namespace

StepPlan PlanSteps(const WorldImpl& w) {
  StepPlan plan;
  plan.clumps = w.plan.clumps, plan.rowsAreState = w.plan.rowsAreState;
  // The walls add onto the sums rows. They stay there: a sphere scene's second half kick takes
  // them (KickFromSums; StoreSums at the start), a clump scene's gather reads them onto the
  // bodies; both restart the rows for the next step. The store's sphere sums are not written in
  // a clump scene: nothing reads them there.
  AddPairStages(w, plan.firstForces);
  plan.firstForces.Add(EStage::SumsTail);
  if (plan.clumps) plan.firstForces.Add(EStage::ClumpGather);
  if (w.walls.anyMoving) plan.firstForces.Add(EStage::WallWork);
  if (!plan.clumps) plan.firstForces.Add(EStage::StoreSums);  // the first half kick reads them

  plan.callStart = plan.clumps ? EStage::ClumpKickDrift : EStage::SphereKickDrift;
  if (plan.clumps) plan.forces.Add(EStage::ClumpPlace);
  plan.forces.Add(EStage::Clock);
  plan.forces.Add(EStage::Neighbours);
  AddPairStages(w, plan.forces);
  // A sphere scene's step end takes the walls in its own stage (SphereStepEnd); a clump scene's
  // gather needs every sphere's sums first.
  if (plan.clumps) plan.forces.Add(EStage::SumsTail);
  plan.stepEnd.Add(plan.clumps ? EStage::ClumpStepEnd : EStage::SphereStepEnd);
  plan.callEnd.Add(plan.clumps ? EStage::ClumpCallEnd : EStage::SphereCallEnd);
  if (w.walls.anyMoving) plan.stepEnd.Add(EStage::WallWork), plan.callEnd.Add(EStage::WallWork);
  return plan;
}

namespace {

void Clock(WorldImpl& w) {
  ++w.steps;
  w.time = static_cast<double>(w.steps) * w.dt;
  if (w.walls.anyMoving) MoveWalls(w.walls, w.time);
}

double LargestMove2(const WorldImpl& w) {
  double moved2 = 0.0;
  for (double m : w.blockMoved2) moved2 = MoveSinceBuild::Larger(moved2, m);
  return moved2;
}

void Neighbours(WorldImpl& w, StepStatus& ioStatus) {
  if (!(LargestMove2(w) <= 0.25 * w.skin * w.skin)) ioStatus = RebuildNeighbours(w);
  else if (w.walls.anyMoving && WallsShiftedPastHalfSkin(w.walls, w.wallCandidates, w.skin))
    RefreshWallCandidates(w.walls, w.skin, w.features.recordContacts, w.store, w.wallCandidates);
}

void PairsInOnePass(WorldImpl& w) {
  ComputePairForcesWideInRows(w.store, w.pairs, w.materials, w.dt, w.features, w.sphereSums);
}

void FloatPairsInOnePass(WorldImpl& w) {
  ResetForces(w.store, w.SumsStart(), 0, w.store.count);
  ComputePairForces(w.store, w.pairs, w.materials, w.dt, w.features);
  LoadSphereSums(w.store, w.features.SumsRolling(), 0, w.store.count, w.sphereSums);
}

void PlanPairWork(WorldImpl& w) {
  w.pairWork = w.CrossingInParallel() ? PairWorkPlan<cWorkBlocks>::Balanced(w.pairSegmentEnd)
                                      : PairWorkPlan<cWorkBlocks>::Direct(w.pairSegmentEnd);
}

void CrossingPairs(WorldImpl& w) {
  PairList crossing = w.PairSegmentOf(cWorkBlocks);
  ComputePairForces(w.store, crossing, w.materials, w.dt, w.features);
  LoadSphereSums(w.store, w.features.SumsRolling(), 0, w.store.count, w.sphereSums);
}

/// The store's sums from their rows, which then restart for the next force pass (WorldImpl::sphereSums).
void StoreSums(WorldImpl& w) {
  StoreSphereSums(w.sphereSums, w.features.SumsRolling(), 0, w.store.count, w.store);
  ResetSphereSums(w.store, w.SumsStart(), 0, w.store.count, w.sphereSums);
}

/// After a force pass of a scene with moving walls: the blocks' power summed in block order (so
/// any thread count gives the same bits), and after a step its work by the trapezoid rule,
/// dt (P_start + P_end) / 2, added to wallWork.
void WallWork(WorldImpl& w) {
  double power = 0.0;
  for (double& p : w.blockWallPower) power += p, p = 0.0;
  if (w.steps > 0) w.wallWork += 0.5 * w.dt * (w.wallPower + power);
  w.wallPower = power;
}

}  // namespace

void RunStage(WorldImpl& w, EStage stage, StepStatus& ioStatus) {
  switch (stage) {
    case EStage::Clock: Clock(w); break;
    case EStage::Neighbours: Neighbours(w, ioStatus); break;
    case EStage::PairsInOnePass: PairsInOnePass(w); break;
    case EStage::FloatPairsInOnePass: FloatPairsInOnePass(w); break;
    case EStage::PlanPairWork: PlanPairWork(w); break;
    case EStage::CrossingPairs: CrossingPairs(w); break;
    case EStage::StoreSums: StoreSums(w); break;
    case EStage::WallWork: WallWork(w); break;
    default: DEM_ASSERT(RunsOnBlocks(stage)); w.pool.Run(w, stage); break;
  }
}

StepStatus AdvanceSteps(WorldImpl& w, std::int64_t count) {
  if (count <= 0) return {};
  // Between two steps of one call the second half kick and the next first one take the same sums
  // in one sweep (the bits of two sweeps); the call's last step, or a step that failed, ends with
  // the second half kick alone, so that the state between calls is the velocity Verlet state with
  // the store holding the last sums.
  const StepPlan& plan = w.plan;
  StepStatus unused;
  RunStage(w, plan.callStart, unused);
  for (std::int64_t k = 1;; ++k) {
    const StepStatus status = RunStages(w, plan.forces);
    const bool next = k < count && status.Ok();
    RunStages(w, next ? plan.stepEnd : plan.callEnd);
    if (!next) return status;  // the state between calls has its arrays: the step end unpacked them
  }
}

}  // namespace dem
