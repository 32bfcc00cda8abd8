// The step loop and the World facade.
//
// One step (velocity Verlet, forces once per step):
//   kick h = dt/2  ->  drift dt  ->  move walls to t + dt  ->  rebuild neighbours if any sphere
//   moved more than skin/2 since the last build  ->  forces  ->  kick h = dt/2.
// Nothing here allocates: every array was carved in Create from the caller's block.
#include "dem/world.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <new>
#include <numbers>

#include "step/scene_check.h"
#include "step/integrate.h"
#include "step/world_impl.h"

namespace dem {

void WorldImpl::Layout(Arena& arena, const SceneDesc& scene, const Capacity& cap) {
  features.rolling = false;
  for (const InteractionDesc& it : scene.interactions) features.rolling |= it.rollingFriction > 0.0;
  features.recordContacts = scene.recordContacts;
  const int wallCount = static_cast<int>(scene.walls.size());
  LayoutParticleStore(arena, cap.maxSpheres, wallCount, features.rolling, features.recordContacts, store);
  store.count = static_cast<std::int64_t>(scene.bodies.size());
  LayoutWallStore(arena, scene, walls);
  LayoutMaterialTable(arena, scene, materials);
  LayoutCellList(arena, cap.maxSpheres, cap.maxCells, cells);
  LayoutPairList(arena, cap.maxPairs, features.recordContacts, pairs);
  permuteScratch = arena.Allocate<std::uint64_t>(store.capacity);
}

StepStatus WorldImpl::Initialise(const SceneDesc& scene) {
  bodyCount = static_cast<std::int64_t>(scene.bodies.size());
  double minRadius = INFINITY, maxRadius = 0.0;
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
  gravity = scene.gravity;
  dt = SceneTimeStep(scene);
  skin = scene.skin > 0.0 ? scene.skin : (bodyCount > 0 ? 0.2 * minRadius : 0.0);
  cells.cellSize = bodyCount > 0 ? 2.0 * maxRadius + skin : 1.0;
  resortEvery = scene.resortEvery > 0 ? scene.resortEvery : 1;
  time = 0.0;
  steps = 0;
  StepStatus status = RebuildNeighbours();
  if (status.Ok()) ComputeForces();
  return status;
}

StepStatus WorldImpl::RebuildNeighbours() {
  SaveHistory(pairs, store.id);
  StepStatus status = BuildCellList(store.posX, store.posY, store.posZ, store.id, store.count, cells);
  if (!status.Ok()) return status;
  peak.cells = std::max(peak.cells, cells.cellCount);
  if (rebuilds % resortEvery == 0) {
    PermuteParticleStore(store, cells.order, permuteScratch);
    for (std::int64_t k = 0; k < store.count; ++k) cells.order[k] = static_cast<std::int32_t>(k);
  }
  ++rebuilds;
  const std::int64_t found = FindPairs(cells, store.posX, store.posY, store.posZ, store.radius, skin,
                                       pairs.a, pairs.b, pairs.capacity);
  peak.pairs = std::max(peak.pairs, found);
  pairs.count = std::min(found, pairs.capacity);
  RestoreHistory(pairs, store.id);
  for (std::int64_t i = 0; i < store.count; ++i)
    store.refX[i] = store.posX[i], store.refY[i] = store.posY[i], store.refZ[i] = store.posZ[i];
  if (found > pairs.capacity) {
    status.bits |= cStepPairsFull;
    status.needed = found;
  }
  return status;
}

void WorldImpl::ComputeForces() {
  ResetForces(store, gravity);
  ComputePairForces(store, pairs, materials, dt, features);
  if (walls.count > 0) ComputeWallForces(store, walls, materials, dt, features);
}

StepStatus WorldImpl::StepOnce() {
  const double half = 0.5 * dt;
  Kick(store, half);
  const double moved2 = Drift(store, dt);
  ++steps;
  time = static_cast<double>(steps) * dt;
  if (walls.anyMoving) MoveWalls(walls, time);
  StepStatus status;
  if (!(moved2 <= 0.25 * skin * skin)) status = RebuildNeighbours();
  ComputeForces();
  Kick(store, half);
  return status;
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
  for (std::int64_t k = 0; k < count; ++k) {
    const StepStatus status = mImpl->StepOnce();
    if (!status.Ok()) return status;
  }
  return {};
}

double World::Time() const { return mImpl->time; }
std::int64_t World::StepCount() const { return mImpl->steps; }
double World::Dt() const { return mImpl->dt; }
std::int64_t World::BodyCount() const { return mImpl->bodyCount; }
std::int64_t World::SphereCount() const { return mImpl->store.count; }
PeakUsage World::Peak() const { return mImpl->peak; }
std::size_t World::ArenaBytes() const { return mImpl->arenaBytes; }
std::int64_t World::NeighbourRebuilds() const { return mImpl->rebuilds; }

BodyState World::Body(std::int64_t id) const {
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
    emit(s.id[i], s.id[j], w.pairs.overlap[p], w.pairs.normalForce[p], w.pairs.tangentialForce[p],
         w.materials.Pair(s.material[i], s.material[j]).muS);
  }
  for (int k = 0; k < w.walls.count; ++k)
    for (std::int64_t i = 0; i < s.count; ++i) {
      if (!(s.wallOverlap[k][i] > 0.0)) continue;
      emit(s.id[i], -1 - k, s.wallOverlap[k][i], s.wallNormalForce[k][i], s.wallTangentialForce[k][i],
           w.materials.Pair(s.material[i], w.walls.walls[k].material).muS);
    }
  return n;
}

}  // namespace dem
