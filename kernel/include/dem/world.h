#pragma once
/// The DEM world: one caller-provided block of memory holding every array, stepped in place.
///
///   Capacity cap = CapacityForScene(scene);
///   std::size_t bytes = World::RequiredBytes(scene, cap);
///   void* block = std::aligned_alloc(World::cAlignment, bytes);
///   World* world = World::Create(scene, cap, block, bytes);   // throws SceneError on bad input
///   StepStatus s = world->Step(1000);                          // never allocates, never throws
///   world->~World(); std::free(block);

#include <cstddef>
#include <cstdint>

#include "dem/capacity.h"
#include "dem/scene_desc.h"
#include "dem/step_status.h"
#include "dem/vec3.h"

namespace dem {

/// State of one rigid body, world frame.
struct BodyState {
  Vec3 position;         ///< (unit: m)
  Vec3 velocity;         ///< (unit: m/s)
  Vec3 angularVelocity;  ///< (unit: rad/s)
  Quat orientation;      ///< body-to-world
  double radius = 0.0;   ///< bounding radius about the position (unit: m)
  double mass = 0.0;     ///< (unit: kg)
};

/// Position and size of one component sphere.
struct SphereState {
  Vec3 position;            ///< (unit: m)
  double radius = 0.0;      ///< (unit: m)
  std::int64_t body = -1;   ///< owning body's stable id
};

/// One active sphere-sphere or sphere-wall contact, as last computed (see SceneDesc notes).
struct ContactRecord {
  std::int64_t bodyA = -1;     ///< stable body id
  std::int64_t bodyB = -1;     ///< stable body id, or -1 - wall index for a wall
  double overlap = 0.0;        ///< delta_n (unit: m)
  double normalForce = 0.0;    ///< |F_n + F_nd| (unit: N)
  double tangentialForce = 0.0;  ///< |F_t| (unit: N)
  double staticFriction = 0.0;   ///< mu_s of the pair
};

/// The contact that overlaps most for its size at the current positions (World::DeepestOverlap).
struct DeepestContact {
  std::int64_t bodyA = -1;   ///< stable body id; -1 when nothing touches
  std::int64_t bodyB = -1;   ///< stable body id, or -1 - wall index for a wall
  double overlap = 0.0;      ///< delta_n (unit: m)
  double radius = 0.0;       ///< the smaller sphere radius of the two; the sphere's own for a wall (unit: m)
};

class WorldImpl;

class World {
 public:
  static constexpr std::size_t cAlignment = 64;

  /// Bytes of the block World::Create needs for this scene and capacity.
  static std::size_t RequiredBytes(const SceneDesc& scene, const Capacity& cap);

  /// Builds the world inside `memory` (cAlignment-aligned, at least RequiredBytes). Throws SceneError.
  static World* Create(const SceneDesc& scene, const Capacity& cap, void* memory, std::size_t bytes);

  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances `count` steps; stops early at the first step whose status is not Ok.
  StepStatus Step(std::int64_t count = 1);

  double Time() const;            ///< simulated time (unit: s)
  std::int64_t StepCount() const;
  double Dt() const;              ///< (unit: s)
  std::int64_t BodyCount() const;
  std::int64_t SphereCount() const;
  /// By stable id, 0 .. BodyCount()-1. A clump reports its centre of mass and the orientation
  /// of the frame its spheres were given in.
  BodyState Body(std::int64_t id) const;
  /// Component spheres by stable sphere id, 0 .. SphereCount()-1 (a body's spheres are consecutive).
  SphereState Sphere(std::int64_t sphere) const;
  std::int64_t SphereOwner(std::int64_t sphere) const;
  Vec3 WallOffset(int wall) const;  ///< displacement of a wall from its scene position (unit: m)
  double KineticEnergy() const;     ///< translational + rotational (unit: J)

  /// Copies up to `max` active contacts into `out`; returns how many there are in all.
  /// Forces are those of the last step; only filled when SceneDesc::recordContacts is set.
  std::int64_t Contacts(ContactRecord* out, std::int64_t max) const;

  /// The contact of largest overlap / smaller radius at the current positions, over the neighbour
  /// pairs and the wall candidates (every contact there can be). Reads only; O(pairs + spheres near
  /// walls), for a watchdog called every many steps, not for the step itself.
  DeepestContact DeepestOverlap() const;

  /// Energy held in the normal Hertz springs of the contacts at the current positions (unit: J):
  /// what a start state with overlaps can release. Reads only, as DeepestOverlap.
  double ElasticEnergy() const;

  /// Work the moving walls have done on the spheres since Create (unit: J): over each step, dt times
  /// the mean of the power sum F . v_wall of its start and end forces (F on the sphere, v_wall the
  /// wall's velocity), summed by the wall pass for moving walls only. Negative where the spheres
  /// push a wall that gives way. Zero in a scene whose walls all stand. Kept in the state image, so a
  /// restored world continues it; the same bits on any thread count.
  double WallWork() const;

  /// Checkpoints: the whole dynamic state (every store, list and contact history, the time and the
  /// counters) as an image in a caller-given buffer, which RestoreState puts back into a world made
  /// from the same scene and capacity on any thread count: stepping on then gives the same bits as
  /// never having stopped. Neither allocates.
  std::size_t StateBytes() const;
  /// Writes the image into out[0, StateBytes()). Throws SceneError when `bytes` is too small.
  void SaveState(void* out, std::size_t bytes) const;
  /// Replaces the state by an image of SaveState. Throws SceneError naming the mismatch when the
  /// image is not one of this scene's layout (the state is then unchanged).
  void RestoreState(const void* image, std::size_t bytes);

  PeakUsage Peak() const;
  std::size_t ArenaBytes() const;   ///< bytes of the block in use
  std::int64_t NeighbourRebuilds() const;
  int Threads() const;  ///< threads the step runs on (SceneDesc::threads, at most the work blocks)

 private:
  explicit World(WorldImpl* impl) : mImpl(impl) {}
  WorldImpl* mImpl;
};

/// ISA, precision and determinism settings of this build, e.g. "simd=scalar precision=double fp-contract=off".
const char* BuildConfigString();

}  // namespace dem
