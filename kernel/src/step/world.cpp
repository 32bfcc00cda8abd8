// The World facade: its public methods over the world's state (world_impl.h). The setup is in
// world_setup.cpp, the step's stages and their order in step_stages.cpp and step_pipeline.cpp, the
// neighbour rebuild in neighbour_rebuild.cpp, the state image in world_state.cpp.
#include "dem/world.h"

#include <new>
#include <string>

#include "step/clump_motion.h"
#include "step/quaternion.h"
#include "step/scene_check.h"
#include "step/step_pipeline.h"
#include "step/worldimpl.h"
#include "step/world_setup.h"

namespace dem {

std::size_t World::RequiredBytes(const SceneDesc& scene, const Capacity& cap) {
  Arena measure;
  measure.AllocateBytes(sizeof(World));
  measure.AllocateBytes(sizeof(WorldImpl));
  WorldImpl layout;
  LayoutWorld(layout, measure, scene, cap);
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
  LayoutWorld(*impl, arena, scene, cap);
  impl->arenaBytes = arena.Used();
  auto* world = new (worldMemory) World(impl);
  const StepStatus status = InitialiseWorld(*impl, scene);
  if (!status.Ok()) {
    world->~World();
    throw SceneError("initial state: " + Describe(status));
  }
  return world;
}

World::~World() { mImpl->~WorldImpl(); }

StepStatus World::Step(std::int64_t count) { return AdvanceSteps(*mImpl, count); }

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
  if (mImpl->plan.clumps) {
    const ClumpStore& c = mImpl->clumps;
    const std::int32_t k = c.slotOf[id], t = c.templateOf[k];
    const ClumpTemplateTable& shape = c.templates;
    BodyState b;
    b.position = {c.posX[k], c.posY[k], c.posZ[k]};
    b.velocity = {c.velX[k], c.velY[k], c.velZ[k]};
    b.angularVelocity = ClumpAngularVelocity(c, k);
    // Report the scene's body frame: q_scene = q_principal_to_world * conj(q_principal_to_scene).
    b.orientation = Normalised(Multiply({c.qW[k], c.qX[k], c.qY[k], c.qZ[k]},
                                        Conjugate({shape.frameW[t], shape.frameX[t], shape.frameY[t], shape.frameZ[t]})));
    b.radius = shape.boundRadius[t];
    b.mass = shape.mass[t];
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
  if (mImpl->plan.clumps) {
    const ClumpStore& c = mImpl->clumps;
    double energy = 0.0;
    // In id order: the sum does not depend on the bodies' slots (the rest rule reads it).
    for (std::int64_t id = 0; id < c.count; ++id) {
      const std::int32_t b = c.slotOf[id], t = c.templateOf[b];
      const double* inv = c.templates.inverseRows + cTemplateRow * static_cast<std::int64_t>(t);  // 1/M, 1/I
      const double v2 = c.velX[b] * c.velX[b] + c.velY[b] * c.velY[b] + c.velZ[b] * c.velZ[b];
      energy += 0.5 * c.templates.mass[t] * v2 + 0.5 * (c.momX[b] * c.momX[b] * inv[1] + c.momY[b] * c.momY[b] * inv[2] +
                                                        c.momZ[b] * c.momZ[b] * inv[3]);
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
