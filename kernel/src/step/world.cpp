// The step loop and the World facade.
//
// One step (velocity Verlet, forces once per step):
//   kick h = dt/2  ->  drift dt (and the kinematic rows the force passes load, in the same sweep)
//   ->  move walls to t + dt  ->  rebuild neighbours if any sphere moved more than skin/2 since
//   the last build (or else refresh the wall candidates if a wall moved skin/2 since their last
//   refresh)  ->  forces (each sphere's sums start at m g in its sums row, the pairs and then the
//   walls add onto it)  ->  kick h = dt/2.
// Within one World::Step(count) the second half kick of a step and the first of the next take the
// same sums, so they go in one sweep with the drift (KickKickDrift; the bits of separate sweeps),
// and the walls, the pair rows' scatter and that sweep run block by block in one parallel phase;
// the call's last step ends with the second half kick alone, which gives the store its sums.
// In a scene of the double law the sweeps between steps write the kinematic rows alone (the
// spheres' state within a call, rowsAreState); the rebuild and the call's end unpack the arrays.
// A clump scene's step end gathers its bodies' sums, kicks them twice and drifts them in one
// sweep (GatherKickKickDriftClumps); the spheres are placed in the next step's first phase.
// Nothing here allocates: every array was carved in Create from the caller's block.
//
// Threads: every phase runs over cWorkBlocks fixed blocks (sphere slots, bodies, pair segments),
// whatever the thread count. Pairs inside one block touch only that block's spheres, so blocks run
// at the same time; the pairs across blocks then run on one thread, in list order, or (more than
// one thread, double law) into per-pair rows that each block adds onto its own spheres in list
// order (pair_results.h), computed in equal shares together with the tails of the larger blocks'
// pairs (pair_work.h). Each sphere's sums are therefore taken in one fixed order (its block's
// pairs, the crossing pairs, the walls), and one thread gives the same bits as two. Each block
// adds the walls' contacts with its own spheres, wall by wall (a sphere is listed once per wall).
// A rebuild permutes the store's arrays, searches cell ranges for pairs (each range partitioned
// by its own block), saves and restores history and lists the wall candidates in parallel too;
// the cell list and the buckets of the history carry are laid out on one thread.
#include "dem/world.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <new>
#include <numbers>

#include "contact/pair_pass_wide.h"
#include "step/scene_check.h"
#include "clump/mass_properties.h"
#include "step/clump_motion.h"
#include "step/clump_place.h"
#include "step/integrate.h"
#include "step/lane_loop.h"
#include "step/world_impl.h"
#include "store/kinematic_rows.h"

namespace dem {

void WorldImpl::Layout(Arena& arena, const SceneDesc& scene, const Capacity& cap) {
  stateBegin = arena.Used();
  const int wallCount = static_cast<int>(scene.walls.size());
  hasClumps = false;
  std::int64_t spheres = 0;
  for (const BodyDesc& b : scene.bodies) {
    hasClumps |= !b.spheres.empty();
    spheres += b.spheres.empty() ? 1 : static_cast<std::int64_t>(b.spheres.size());
  }
  features = ContactFeaturesOf(scene, hasClumps);
  rowsAreState = !features.floatPairs;
  LayoutParticleStore(arena, cap.maxSpheres, wallCount, features.SumsRolling(), features.recordContacts, hasClumps,
                      store, features.BodyLever());
  store.count = spheres;
  if (hasClumps) LayoutClumpStore(arena, cap.maxBodies, clumps);
  clumps.count = hasClumps ? static_cast<std::int64_t>(scene.bodies.size()) : 0;
  LayoutWallStore(arena, scene, walls);
  LayoutWallCandidates(arena, wallCount, cap.maxSpheres, wallCandidates);
  LayoutMaterialTable(arena, scene, materials);
  LayoutCellList(arena, cap.maxSpheres, cap.maxCells, cells);
  LayoutPairList(arena, cap.maxPairs, features.recordContacts, pairs);
  // Everything above is the state a checkpoint holds (world_state.cpp); what follows is scratch
  // of a step: the force passes' sums rows, the rebuild's history carry, and the crossing rows
  // only on more than one thread.
  stateEnd = arena.Used();
  LayoutSphereSums(arena, cap.maxSpheres, sphereSums);
  LayoutHistoryCarry(arena, cap.maxSpheres, cap.maxPairs, cWorkBlocks, historyCarry);
  if (scene.threads > 1 && !features.floatPairs) LayoutPairRows(arena, cap.maxPairs, crossingRows);
  permuteScratch = arena.Allocate<std::uint64_t>(store.capacity * cWorkBlocks);
  wallPartCount = arena.Allocate<std::int64_t>(static_cast<std::int64_t>(wallCount) * cWorkBlocks);
  if (hasClumps) bodyOrder = arena.Allocate<std::int32_t>(PadToLanes(cap.maxBodies));
}

StepStatus WorldImpl::Initialise(const SceneDesc& scene) {
  bodyCount = static_cast<std::int64_t>(scene.bodies.size());
  double minRadius = INFINITY, maxRadius = 0.0;
  if (hasClumps)
    InitialiseClumps(scene, minRadius, maxRadius);
  else
    InitialiseSpheres(scene, minRadius, maxRadius);
  features.alikeSpheres = SpheresAlike(store);
  gravity = scene.gravity;
  dt = SceneTimeStep(scene);
  skin = scene.skin > 0.0 ? scene.skin : (bodyCount > 0 ? 0.2 * minRadius : 0.0);
  cells.cellSize = bodyCount > 0 ? 2.0 * maxRadius + skin : 1.0;
  resortEvery = scene.resortEvery > 0 ? scene.resortEvery : 1;
  time = 0.0;
  steps = 0;
  for (int k = 0; k <= cWorkBlocks; ++k) {
    sphereBlock[k] = store.count * k / cWorkBlocks;
    bodyBlock[k] = clumps.count * k / cWorkBlocks;
  }
  pool.Start(scene.threads);
  if (hasClumps) {
    RefreshClumpFrames(clumps);
    PlaceClumpSpheres(store, clumps, true, 0, store.count);
  }
  PackKinematicRows(store, 0, store.count);
  StepStatus status = RebuildNeighbours();
  if (status.Ok()) {
    ComputeForces();
    if (walls.anyMoving) TakeWallWork();
    // The first half kick reads a sphere scene's sums in the store.
    if (!hasClumps) StoreSphereSums(sphereSums, features.SumsRolling(), 0, store.count, store);
  }
  return status;
}

void WorldImpl::InitialiseSpheres(const SceneDesc& scene, double& minRadius, double& maxRadius) {
  for (std::int64_t i = 0; i < bodyCount; ++i) {
    const BodyDesc& b = scene.bodies[static_cast<std::size_t>(i)];
    const double density = scene.materials[static_cast<std::size_t>(b.material)].density;
    const double mass = density * 4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius;
    store.posX[i] = b.position.x, store.posY[i] = b.position.y, store.posZ[i] = b.position.z;
    store.velX[i] = b.velocity.x, store.velY[i] = b.velocity.y, store.velZ[i] = b.velocity.z;
    store.angX[i] = b.angularVelocity.x, store.angY[i] = b.angularVelocity.y;
    store.angZ[i] = b.angularVelocity.z;
    store.radius[i] = b.radius;
    store.mass[i] = mass;
    store.invMass[i] = 1.0 / mass;
    store.invInertia[i] = 1.0 / (0.4 * mass * b.radius * b.radius);
    store.material[i] = b.material;
    store.id[i] = static_cast<std::int32_t>(i);
    store.slotOf[i] = static_cast<std::int32_t>(i);
    minRadius = std::fmin(minRadius, b.radius);
    maxRadius = std::fmax(maxRadius, b.radius);
  }
}

namespace {

Quat Multiply(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Vec3 Rotate(const Quat& q, const Vec3& v) {
  const Quat r = Multiply(Multiply(q, {0.0, v.x, v.y, v.z}), {q.w, -q.x, -q.y, -q.z});
  return {r.x, r.y, r.z};
}

Quat Normalised(const Quat& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

}  // namespace

void WorldImpl::InitialiseClumps(const SceneDesc& scene, double& minRadius, double& maxRadius) {
  // Bodies of one shape share their mass properties: compute each distinct shape once (a fill
  // of ten thousand identical grains costs one evaluation).
  const std::vector<ClumpSphere>* lastShape = nullptr;
  int lastMaterial = -1;
  MassProperties props;
  std::int32_t sphere = 0;
  for (std::int64_t b = 0; b < bodyCount; ++b) {
    const BodyDesc& desc = scene.bodies[static_cast<std::size_t>(b)];
    const std::vector<ClumpSphere> single{{{0.0, 0.0, 0.0}, desc.radius}};
    const std::vector<ClumpSphere>& shape = desc.spheres.empty() ? single : desc.spheres;
    const bool same = lastShape != nullptr && lastMaterial == desc.material && lastShape->size() == shape.size() &&
                      std::equal(shape.begin(), shape.end(), lastShape->begin(), [](const ClumpSphere& a, const ClumpSphere& c) {
                        return a.radius == c.radius && a.offset.x == c.offset.x && a.offset.y == c.offset.y &&
                               a.offset.z == c.offset.z;
                      });
    if (!same) {
      props = UnionMassProperties(shape, scene.materials[static_cast<std::size_t>(desc.material)].density);
      lastShape = desc.spheres.empty() ? nullptr : &desc.spheres;
      lastMaterial = desc.material;
    }
    // Principal frame: world orientation q = q_scene * q_principal; centre of mass in the world.
    const Quat sceneQ = Normalised(desc.orientation);
    const Quat q = Normalised(Multiply(sceneQ, props.principalToInput));
    const Vec3 com = Rotate(sceneQ, props.centre);
    clumps.posX[b] = desc.position.x + com.x, clumps.posY[b] = desc.position.y + com.y;
    clumps.posZ[b] = desc.position.z + com.z;
    clumps.velX[b] = desc.velocity.x, clumps.velY[b] = desc.velocity.y, clumps.velZ[b] = desc.velocity.z;
    clumps.qW[b] = q.w, clumps.qX[b] = q.x, clumps.qY[b] = q.y, clumps.qZ[b] = q.z;
    clumps.frameW[b] = props.principalToInput.w, clumps.frameX[b] = props.principalToInput.x;
    clumps.frameY[b] = props.principalToInput.y, clumps.frameZ[b] = props.principalToInput.z;
    clumps.mass[b] = props.mass;
    clumps.invMass[b] = 1.0 / props.mass;
    clumps.invIx[b] = 1.0 / props.inertia[0];
    clumps.invIy[b] = 1.0 / props.inertia[1];
    clumps.invIz[b] = 1.0 / props.inertia[2];
    // L_body = I (R^T omega_world).
    const Quat inverse{q.w, -q.x, -q.y, -q.z};
    const Vec3 wBody = Rotate(inverse, desc.angularVelocity);
    clumps.momX[b] = props.inertia[0] * wBody.x, clumps.momY[b] = props.inertia[1] * wBody.y;
    clumps.momZ[b] = props.inertia[2] * wBody.z;
    clumps.angX[b] = desc.angularVelocity.x, clumps.angY[b] = desc.angularVelocity.y;
    clumps.angZ[b] = desc.angularVelocity.z;
    clumps.id[b] = static_cast<std::int32_t>(b);
    clumps.slotOf[b] = static_cast<std::int32_t>(b);
    clumps.firstSphere[b] = sphere;
    clumps.sphereCount[b] = static_cast<std::int32_t>(shape.size());
    const Quat toPrincipal{props.principalToInput.w, -props.principalToInput.x, -props.principalToInput.y,
                           -props.principalToInput.z};
    double bound = 0.0;
    for (const ClumpSphere& c : shape) {
      const Vec3 off = Rotate(toPrincipal, {c.offset.x - props.centre.x, c.offset.y - props.centre.y,
                                            c.offset.z - props.centre.z});
      store.offX[sphere] = off.x, store.offY[sphere] = off.y, store.offZ[sphere] = off.z;
      store.radius[sphere] = c.radius;
      // Contacts see the body's mass (m* of docs/design.md section 1); inertia lives on the body.
      store.mass[sphere] = props.mass;
      store.invMass[sphere] = 1.0 / props.mass;
      store.invInertia[sphere] = 0.0;
      store.material[sphere] = desc.material;
      store.id[sphere] = sphere;
      store.slotOf[sphere] = sphere;
      store.owner[sphere] = static_cast<std::int32_t>(b);
      bound = std::fmax(bound, std::sqrt(off.x * off.x + off.y * off.y + off.z * off.z) + c.radius);
      minRadius = std::fmin(minRadius, c.radius);
      maxRadius = std::fmax(maxRadius, c.radius);
      ++sphere;
    }
    clumps.boundRadius[b] = bound;
  }
}

namespace {

// The parallel parts of a rebuild. Each gives the serial result: the arrays permute
// independently, the cell ranges' pair lists join into FindPairs' list, and each pair looks its
// history up on its own.

/// Block k's stretch of the old pair list for saving its history.
void HistoryStretch(const WorldImpl& w, int block, std::int64_t& outBegin, std::int64_t& outEnd) {
  const std::int64_t n = w.pairs.count;
  outBegin = n * block / cWorkBlocks, outEnd = n * (block + 1) / cWorkBlocks;
}

void CountHistoryBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  std::int64_t begin, end;
  HistoryStretch(w, block, begin, end);
  CountHistoryPart(w.pairs, begin, end, w.store.count, block, w.historyCarry);
}

void CarryHistoryBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  std::int64_t begin, end;
  HistoryStretch(w, block, begin, end);
  CarryHistoryPart(w.pairs, begin, end, block, w.historyCarry);
}

/// A re-sort: block k's part of the history carry (which reads only the old list) and of the
/// arrays' permutation.
void PermuteBlock(void* context, int block) {
  CarryHistoryBlock(context, block);
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  auto* scratch = static_cast<std::uint64_t*>(w.permuteScratch) + block * w.store.capacity;
  PermuteParticleArrays(w.store, w.cells.order, scratch, block, cWorkBlocks);
  if (w.hasClumps) PermuteClumpArrays(w.clumps, w.bodyOrder, scratch, block, cWorkBlocks);
}

/// Block k's kinematic rows (after a re-sort: the rows are not permuted).
void PackBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  PackKinematicRows(w.store, w.sphereBlock[block], w.sphereBlock[block + 1]);
}

/// Block k's position, velocity and spin arrays from its rows (WorldImpl::rowsAreState).
void UnpackBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  UnpackKinematicRows(w.store, w.sphereBlock[block], w.sphereBlock[block + 1]);
}

/// Pairs of scratch for each block of a parallel pair search.
std::int64_t ScratchShare(const PairList& l) { return l.capacity / cWorkBlocks; }

/// Block k searches its range of cells into its share of the scratch and counts its pairs of each
/// segment (PartitionPairs' segments).
void FindPairsBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  const PairList& l = w.pairs;
  const std::int64_t share = ScratchShare(l);
  std::int32_t *const a = l.scratchA + block * share, *const b = l.scratchB + block * share;
  const std::int64_t found = FindPairsInCells(w.cells, w.store.placeRows, w.store.owner, w.skin, w.cellSplit[block],
                                              w.cellSplit[block + 1], a, b, share);
  w.blockFound[block] = found;
  std::int64_t* count = w.blockSegmentAt[block];
  std::fill(count, count + cWorkBlocks + 1, 0);
  if (found <= share) CountPairSegments(a, b, found, w.sphereBlock, cWorkBlocks, count);
}

/// Block k copies the pairs it found to their places in the partitioned list.
void PlacePairsBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  PairList& l = w.pairs;
  const std::int64_t share = ScratchShare(l);
  CopyPairsToSegments(l.scratchA + block * share, l.scratchB + block * share, w.blockFound[block], w.sphereBlock,
                      cWorkBlocks, w.blockSegmentAt[block], l.a, l.b);
}

/// The rest of a rebuild, block k's part: the history of its share of the new pairs, its
/// spheres' reference positions and their walls' candidates (joined afterwards).
void RebuildTailBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  const std::int64_t n = w.pairs.count;
  PairList part = PairSegment(w.pairs, n * block / cWorkBlocks, n * (block + 1) / cWorkBlocks);
  RestoreHistory(part, w.historyCarry);
  ParticleStore& s = w.store;
  const std::int64_t begin = w.sphereBlock[block], end = w.sphereBlock[block + 1];
  for (std::int64_t i = begin; i < end; ++i) s.refX[i] = s.posX[i], s.refY[i] = s.posY[i], s.refZ[i] = s.posZ[i];
  FindWallCandidates(w.walls, w.skin, w.features.recordContacts, s, begin, end, w.wallCandidates,
                     w.wallPartCount + block * w.walls.count);
}

}  // namespace

std::int64_t WorldImpl::FindNeighbourPairs() {
  const auto serial = [&] {
    const std::int64_t found = FindPairs(cells, store.placeRows, store.owner, skin, pairs.a, pairs.b, pairs.capacity);
    pairs.count = std::min(found, pairs.capacity);
    PartitionPairs(pairs, sphereBlock, cWorkBlocks, pairSegmentEnd);
    return found;
  };
  if (pool.Threads() == 1) return serial();
  // Cell ranges holding equal parts of the sorted spheres.
  for (int k = 0; k < cWorkBlocks; ++k) {
    const auto sphere = static_cast<std::int32_t>(store.count * k / cWorkBlocks);
    cellSplit[k] = std::lower_bound(cells.cellStart, cells.cellStart + cells.cellCount, sphere) - cells.cellStart;
  }
  cellSplit[cWorkBlocks] = cells.cellCount;
  pool.Run(FindPairsBlock, this);
  const std::int64_t share = ScratchShare(pairs);
  std::int64_t found = 0;
  bool fits = true;
  for (int k = 0; k < cWorkBlocks; ++k) fits &= blockFound[k] <= share, found += blockFound[k];
  // A list near its capacity goes again in one piece, which also counts the pairs needed.
  if (!fits || found > pairs.capacity) return serial();
  // The serial search's list is the blocks' parts one after the other, so each segment of its
  // partition holds block 0's pairs of that segment, then block 1's, ...: where each block's go.
  std::int64_t at = 0;
  for (int segment = 0; segment <= cWorkBlocks; ++segment) {
    for (int k = 0; k < cWorkBlocks; ++k) {
      const std::int64_t size = blockSegmentAt[k][segment];
      blockSegmentAt[k][segment] = at;
      at += size;
    }
    pairSegmentEnd[segment] = at;
  }
  pairs.count = found;
  pool.Run(PlacePairsBlock, this);
  return found;
}

StepStatus WorldImpl::RebuildNeighbours() {
  if (rowsAreState) pool.Run(UnpackBlock, this);  // the cell list and the re-sort read the arrays
  StepStatus status = BuildCellList(store.posX, store.posY, store.posZ, store.id, store.count, cells);
  if (!status.Ok()) return status;
  peak.cells = std::max(peak.cells, cells.cellCount);
  const bool resort = rebuilds % resortEvery == 0;
  // Saved under the slots the spheres will have (the pair list still holds the old ones).
  BeginSaveHistory(resort ? cells.order : nullptr, store.count, historyCarry);
  pool.Run(CountHistoryBlock, this);
  PlaceHistoryBuckets(store.count, historyCarry);
  if (!resort) pool.Run(CarryHistoryBlock, this);
  if (resort) {
    // The bodies follow their first spheres: a block's bodies are then the ones whose spheres it
    // holds, and each thread's clump phases touch little of what the other one has just written.
    // Per-body arithmetic does not depend on the slots, so the bits do not either.
    if (hasClumps) {
      OrderBodiesBySpheres(clumps, store, cells.order, sphereBlock, cWorkBlocks, bodyOrder, bodyBlock);
      RelabelOwners(store, clumps.id);
    }
    pool.Run(PermuteBlock, this);
    pool.Run(PackBlock, this);  // the rows are not permuted: packed again from the new slots
    IndexSlotsById(store);
    if (hasClumps) {
      IndexBodySlotsById(clumps);
      RelabelOwners(store, clumps.slotOf);
    }
    for (std::int64_t k = 0; k < store.count; ++k) cells.order[k] = static_cast<std::int32_t>(k);
  }
  ++rebuilds;
  const std::int64_t found = FindNeighbourPairs();
  peak.pairs = std::max(peak.pairs, found);
  pool.Run(RebuildTailBlock, this);
  JoinWallCandidates(walls, sphereBlock, wallPartCount, cWorkBlocks, wallCandidates);
  if (found > pairs.capacity) {
    status.bits |= cStepPairsFull;
    status.needed = found;
  }
  return status;
}

PairList WorldImpl::PairSegmentOf(int segment) const {
  return PairSegment(pairs, segment == 0 ? 0 : pairSegmentEnd[segment - 1], pairSegmentEnd[segment]);
}

double WorldImpl::LargestMove2() const {
  double moved2 = 0.0;
  for (double m : blockMoved2) moved2 = MoveSinceBuild::Larger(moved2, m);
  return moved2;
}

namespace {

// The parallel phases of a step, one block each (see the note at the top).

void ResetAndPairBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  const std::int64_t begin = w.sphereBlock[block], end = w.sphereBlock[block + 1];
  const PairWorkPlan<cWorkBlocks>& plan = w.pairWork;
  PairList head = PairSegment(w.pairs, plan.SegmentBegin(block), plan.headEnd[block]);
  if (!w.CrossingInParallel()) {
    ResetForces(w.store, w.SumsStart(), begin, end);
    return ComputePairForces(w.store, head, w.materials, w.dt, w.features);
  }
  // The block's sums start in their rows and stay there until the step's end (SumsTail) has
  // added the rows of its tail and of the pairs across.
  if (!w.sumsRestarted) ResetSphereSums(w.store, w.SumsStart(), begin, end, w.sphereSums);
  ComputePairForcesWideInRows(w.store, head, w.materials, w.dt, w.features, w.sphereSums);
  plan.ForRowPieces(plan.rowShare[block], plan.rowShare[block + 1], [&](std::int64_t from, std::int64_t to) {
    PairList part = PairSegment(w.pairs, from, to);
    PairRows rows = PairRowsSegment(w.crossingRows, from);
    ComputePairResultsWide(w.store, part, w.materials, w.dt, w.features, rows);
  });
}

/// Block k's share of the sums once the pairs have run: on more than one thread (double law) the
/// rows of its segment's tail and of the pairs across, in list order, then every wall's contacts
/// with its spheres, wall by wall. All of it touches the block's spheres only.
void SumsTail(WorldImpl& w, int block) {
  const std::int64_t begin = w.sphereBlock[block], end = w.sphereBlock[block + 1];
  if (w.CrossingInParallel()) {
    const PairWorkPlan<cWorkBlocks>& plan = w.pairWork;
    const std::int64_t ranges[2][2] = {{plan.headEnd[block], plan.segmentEnd[block]},
                                       {plan.segmentEnd[cWorkBlocks - 1], plan.segmentEnd[cWorkBlocks]}};
    for (const auto& [from, to] : ranges)
      ScatterPairRows(w.sphereSums, w.pairs.a + from, w.pairs.b + from, to - from,
                      PairRowsSegment(w.crossingRows, from), begin, end);
  }
  for (int wall = 0; wall < w.walls.count; ++wall)
    ComputeWallForces(w.store, w.walls, w.wallCandidates, w.materials, w.dt, w.features, wall, begin, end,
                      w.sphereSums, w.blockWallPower[block]);
}

void SumsTailBlock(void* context, int block) { SumsTail(*static_cast<WorldImpl*>(context), block); }

/// A sphere scene's end of a step, block by block: the sums' tail, then the second half kick by
/// the sums rows (which it restarts), and with kNext the next step's first half kick and drift in
/// the same sweep (KickKickDrift: one pass over the spheres and one barrier where there were three).
template <bool kNext>
void SphereStepEndBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  SumsTail(w, block);
  const std::int64_t begin = w.sphereBlock[block], end = w.sphereBlock[block + 1];
  const double h = 0.5 * w.dt;
  if constexpr (kNext) {
    w.blockMoved2[block] = KickKickDrift(w.store, w.sphereSums, w.SumsStart(), h, w.dt, w.rowsAreState, begin, end);
  } else {
    if (w.rowsAreState) UnpackKinematicRows(w.store, begin, end);  // the call's end: the arrays take over
    KickFromSums(w.store, w.sphereSums, w.SumsStart(), h, begin, end);
  }
}

/// A step's first half kick and drift when the last step's second half kick has not taken them.
void KickDriftBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  w.blockMoved2[block] =
      KickDrift(w.store, 0.5 * w.dt, w.dt, w.sphereBlock[block], w.sphereBlock[block + 1]);
}

void ClumpGatherBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  GatherClumpForces(w.clumps, w.store, w.sphereSums, w.gravity, w.bodyBlock[block], w.bodyBlock[block + 1]);
}

/// A clump scene's end of a step, block by block: the bodies' forces from their spheres' rows, the
/// second half kick, and with kNext the next step's first half kick and the drift; without it (the
/// call's end) the block's sphere arrays unpacked from their rows too, as a sphere scene's step
/// end does (the gather and the kick read the rows and write the bodies only).
template <bool kNext>
void ClumpStepEndBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  const std::int64_t begin = w.bodyBlock[block], end = w.bodyBlock[block + 1];
  if constexpr (kNext) {
    GatherKickKickDriftClumps(w.clumps, w.store, w.sphereSums, w.gravity, w.dt, begin, end);
  } else {
    GatherClumpForces(w.clumps, w.store, w.sphereSums, w.gravity, begin, end);
    KickClumps(w.clumps, 0.5 * w.dt, begin, end);
    if (w.rowsAreState) UnpackKinematicRows(w.store, w.sphereBlock[block], w.sphereBlock[block + 1]);
  }
}

void ClumpKickDriftBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  KickClumps(w.clumps, 0.5 * w.dt, w.bodyBlock[block], w.bodyBlock[block + 1]);
  DriftClumps(w.clumps, w.dt, w.bodyBlock[block], w.bodyBlock[block + 1]);
}

void ClumpPlaceBlock(void* context, int block) {
  WorldImpl& w = *static_cast<WorldImpl*>(context);
  w.blockMoved2[block] =
      PlaceClumpSpheres(w.store, w.clumps, !w.rowsAreState, w.sphereBlock[block], w.sphereBlock[block + 1]);
}

}  // namespace

void WorldImpl::ComputePairs() {
  if (pool.Threads() == 1) {
    // The segments and then the pairs across are the whole list in its order: one pass, the sums
    // starting in their rows.
    if (features.floatPairs) {
      ResetForces(store, SumsStart(), 0, store.count);
      ComputePairForces(store, pairs, materials, dt, features);
      LoadSphereSums(store, features.SumsRolling(), 0, store.count, sphereSums);
    } else {
      if (!sumsRestarted) ResetSphereSums(store, SumsStart(), 0, store.count, sphereSums);
      ComputePairForcesWideInRows(store, pairs, materials, dt, features, sphereSums);
    }
  } else {
    const bool rows = CrossingInParallel();
    pairWork =
        rows ? PairWorkPlan<cWorkBlocks>::Balanced(pairSegmentEnd) : PairWorkPlan<cWorkBlocks>::Direct(pairSegmentEnd);
    pool.Run(ResetAndPairBlock, this);
    if (!rows) {
      PairList crossing = PairSegmentOf(cWorkBlocks);
      ComputePairForces(store, crossing, materials, dt, features);
      LoadSphereSums(store, features.SumsRolling(), 0, store.count, sphereSums);
    }
  }
  sumsRestarted = false;
}

void WorldImpl::ComputeForces() {
  ComputePairs();
  // The walls add onto the sums rows. They stay there: a sphere scene's second half kick takes
  // them (KickFromSums; Initialise stores them), a clump scene's gather reads them onto the
  // bodies; both restart the rows for the next step. The store's sphere sums are not written in
  // a clump scene: nothing reads them there.
  pool.Run(SumsTailBlock, this);
  if (hasClumps) {
    pool.Run(ClumpGatherBlock, this);
    sumsRestarted = true;
  }
}

StepStatus WorldImpl::ForcesOfNextStep() {
  if (hasClumps) pool.Run(ClumpPlaceBlock, this);
  const double moved2 = LargestMove2();
  ++steps;
  time = static_cast<double>(steps) * dt;
  if (walls.anyMoving) MoveWalls(walls, time);
  StepStatus status;
  if (!(moved2 <= 0.25 * skin * skin)) status = RebuildNeighbours();
  else if (walls.anyMoving && WallsShiftedPastHalfSkin(walls, wallCandidates, skin))
    RefreshWallCandidates(walls, skin, features.recordContacts, store, wallCandidates);
  ComputePairs();
  if (hasClumps) pool.Run(SumsTailBlock, this);
  return status;
}

StepStatus WorldImpl::Advance(std::int64_t count) {
  if (count <= 0) return {};
  // Each step: kick h, drift dt, forces, kick h. Between two steps of one call the second half
  // kick and the next first one take the same sums in one sweep (the bits of two sweeps); the
  // call's last step, or a step that failed, ends with the second half kick alone, so that the
  // state between calls is the velocity Verlet state with the store holding the last sums.
  pool.Run(hasClumps ? ClumpKickDriftBlock : KickDriftBlock, this);
  for (std::int64_t k = 1;; ++k) {
    const StepStatus status = ForcesOfNextStep();
    const bool next = k < count && status.Ok();
    if (hasClumps) pool.Run(next ? ClumpStepEndBlock<true> : ClumpStepEndBlock<false>, this);
    else pool.Run(next ? SphereStepEndBlock<true> : SphereStepEndBlock<false>, this);
    sumsRestarted = true;
    if (walls.anyMoving) TakeWallWork();
    if (next) continue;
    return status;  // the state between calls has its arrays: the step end unpacked them
  }
}

// ---- World facade ----

std::size_t World::RequiredBytes(const SceneDesc& scene, const Capacity& cap) {
  Arena measure;
  measure.AllocateBytes(sizeof(World));
  measure.AllocateBytes(sizeof(WorldImpl));
  WorldImpl layout;
  layout.Layout(measure, scene, cap);
  return measure.Used();
}

World* World::Create(const SceneDesc& scene, const Capacity& cap, void* memory, std::size_t bytes) {
  CheckScene(scene, cap);
  const std::size_t required = RequiredBytes(scene, cap);
  if (memory == nullptr || reinterpret_cast<std::uintptr_t>(memory) % cAlignment != 0)
    throw SceneError("memory: the block must be non-null and 64-byte aligned");
  if (bytes < required)
    throw SceneError("memory: block of " + std::to_string(bytes) + " bytes, need " + std::to_string(required));
  Arena arena(memory, bytes);
  void* worldMemory = arena.AllocateBytes(sizeof(World));
  auto* impl = new (arena.AllocateBytes(sizeof(WorldImpl))) WorldImpl();
  impl->Layout(arena, scene, cap);
  impl->arenaBytes = arena.Used();
  auto* world = new (worldMemory) World(impl);
  const StepStatus status = impl->Initialise(scene);
  if (!status.Ok()) {
    world->~World();
    throw SceneError("initial state: " + Describe(status));
  }
  return world;
}

World::~World() { mImpl->~WorldImpl(); }

StepStatus World::Step(std::int64_t count) {
  return mImpl->Advance(count);
}

double World::Time() const { return mImpl->time; }
std::int64_t World::StepCount() const { return mImpl->steps; }
double World::Dt() const { return mImpl->dt; }
std::int64_t World::BodyCount() const { return mImpl->bodyCount; }
std::int64_t World::SphereCount() const { return mImpl->store.count; }

std::int64_t World::SphereOwner(std::int64_t sphere) const {
  return mImpl->BodyIdOfSlot(mImpl->store.slotOf[sphere]);
}

SphereState World::Sphere(std::int64_t sphere) const {
  const ParticleStore& s = mImpl->store;
  const std::int32_t i = s.slotOf[sphere];
  return {{s.posX[i], s.posY[i], s.posZ[i]}, s.radius[i], SphereOwner(sphere)};
}
PeakUsage World::Peak() const { return mImpl->peak; }
std::size_t World::ArenaBytes() const { return mImpl->arenaBytes; }
std::int64_t World::NeighbourRebuilds() const { return mImpl->rebuilds; }
int World::Threads() const { return mImpl->pool.Threads(); }

BodyState World::Body(std::int64_t id) const {
  if (mImpl->hasClumps) {
    const ClumpStore& c = mImpl->clumps;
    const std::int32_t k = c.slotOf[id];
    BodyState b;
    b.position = {c.posX[k], c.posY[k], c.posZ[k]};
    b.velocity = {c.velX[k], c.velY[k], c.velZ[k]};
    b.angularVelocity = ClumpAngularVelocity(c, k);
    // Report the scene's body frame: q_scene = q_principal_to_world * conj(q_principal_to_scene).
    b.orientation = Normalised(Multiply({c.qW[k], c.qX[k], c.qY[k], c.qZ[k]},
                                        {c.frameW[k], -c.frameX[k], -c.frameY[k], -c.frameZ[k]}));
    b.radius = c.boundRadius[k];
    b.mass = c.mass[k];
    return b;
  }
  const ParticleStore& s = mImpl->store;
  const std::int32_t i = s.slotOf[id];
  BodyState b;
  b.position = {s.posX[i], s.posY[i], s.posZ[i]};
  b.velocity = {s.velX[i], s.velY[i], s.velZ[i]};
  b.angularVelocity = {s.angX[i], s.angY[i], s.angZ[i]};
  b.radius = s.radius[i];
  b.mass = s.mass[i];
  return b;
}

Vec3 World::WallOffset(int wall) const {
  const Wall& w = mImpl->walls.walls[wall];
  return {w.ox, w.oy, w.oz};
}

double World::KineticEnergy() const {
  if (mImpl->hasClumps) {
    const ClumpStore& c = mImpl->clumps;
    double energy = 0.0;
    // In id order: the sum does not depend on the bodies' slots (the rest rule reads it).
    for (std::int64_t id = 0; id < c.count; ++id) {
      const std::int32_t b = c.slotOf[id];
      const double v2 = c.velX[b] * c.velX[b] + c.velY[b] * c.velY[b] + c.velZ[b] * c.velZ[b];
      energy += 0.5 * c.mass[b] * v2 + 0.5 * (c.momX[b] * c.momX[b] * c.invIx[b] + c.momY[b] * c.momY[b] * c.invIy[b] +
                                              c.momZ[b] * c.momZ[b] * c.invIz[b]);
    }
    return energy;
  }
  const ParticleStore& s = mImpl->store;
  double energy = 0.0;
  for (std::int64_t i = 0; i < s.count; ++i) {
    const double v2 = s.velX[i] * s.velX[i] + s.velY[i] * s.velY[i] + s.velZ[i] * s.velZ[i];
    const double w2 = s.angX[i] * s.angX[i] + s.angY[i] * s.angY[i] + s.angZ[i] * s.angZ[i];
    energy += 0.5 * s.mass[i] * v2 + 0.5 * w2 / s.invInertia[i];
  }
  return energy;
}

std::int64_t World::Contacts(ContactRecord* out, std::int64_t max) const {
  const WorldImpl& w = *mImpl;
  if (!w.features.recordContacts) return 0;
  const ParticleStore& s = w.store;
  std::int64_t n = 0;
  auto emit = [&](std::int64_t a, std::int64_t b, double overlap, double fn, double ft, double mu) {
    if (n < max) out[n] = {a, b, overlap, fn, ft, mu};
    ++n;
  };
  for (std::int64_t p = 0; p < w.pairs.count; ++p) {
    if (!(w.pairs.overlap[p] > 0.0)) continue;
    const std::int32_t i = w.pairs.a[p], j = w.pairs.b[p];
    emit(w.BodyIdOfSlot(i), w.BodyIdOfSlot(j), w.pairs.overlap[p], w.pairs.normalForce[p], w.pairs.tangentialForce[p],
         w.materials.Pair(s.material[i], s.material[j]).muS);
  }
  for (int k = 0; k < w.walls.count; ++k)
    for (std::int64_t i = 0; i < s.count; ++i) {
      if (!(s.wallOverlap[k][i] > 0.0)) continue;
      emit(w.BodyIdOfSlot(static_cast<std::int32_t>(i)), -1 - k, s.wallOverlap[k][i], s.wallNormalForce[k][i], s.wallTangentialForce[k][i],
           w.materials.Pair(s.material[i], w.walls.walls[k].material).muS);
    }
  return n;
}

}  // namespace dem
