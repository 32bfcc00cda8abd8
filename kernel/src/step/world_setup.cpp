// A world's setup: the layout of its arrays in the caller's block, the bodies copied in, the stages
// of its steps chosen, and the first neighbour list and forces.
#include "step/world_setup.h"

#include <cmath>
#include <numbers>

#include "clump/clump_templates.h"
#include "contact/sphere_sums.h"
#include "step/clump_motion.h"
#include "step/clump_place.h"
#include "step/neighbour_rebuild.h"
#include "step/quaternion.h"
#include "step/step_pipeline.h"
#include "step/worldimpl.h"
#include "store/kinematic_rows.h"

namespace dem {

namespace {

/// A body's shape as a template sees it: its spheres, or a clump of its one sphere (`single`).
const std::vector<ClumpSphere>& ShapeOf(const BodyDesc& desc, std::vector<ClumpSphere>& single) {
  single = {{{0.0, 0.0, 0.0}, desc.radius}};
  return desc.spheres.empty() ? single : desc.spheres;
}

/// The clump templates of a scene's bodies, without their mass properties: the table's size.
ClumpTemplates ShapesOf(const SceneDesc& scene) {
  ClumpTemplates shapes;
  std::vector<ClumpSphere> single;
  for (const BodyDesc& desc : scene.bodies) shapes.RegisterShape(ShapeOf(desc, single), desc.material);
  return shapes;
}

}  // namespace

void LayoutWorld(WorldImpl& w, Arena& arena, const SceneDesc& scene, const Capacity& cap) {
  w.stateBegin = arena.Used();
  const int wallCount = static_cast<int>(scene.walls.size());
  // The kind of the steps first: the layout follows it (PlanSteps adds the stages later).
  w.plan = StepPlan{};
  std::int64_t spheres = 0;
  for (const BodyDesc& b : scene.bodies) {
    w.plan.clumps |= !b.spheres.empty();
    spheres += b.spheres.empty() ? 1 : static_cast<std::int64_t>(b.spheres.size());
  }
  w.features = ContactFeaturesOf(scene, w.plan.clumps);
  w.plan.rowsAreState = !w.features.floatPairs;
  LayoutParticleStore(arena, cap.maxSpheres, wallCount, w.features.SumsRolling(), w.features.recordContacts,
                      w.plan.clumps, w.store, w.features.BodyLever());
  w.store.count = spheres;
  if (w.plan.clumps) {
    const ClumpTemplates shapes = ShapesOf(scene);
    LayoutClumpStore(arena, cap.maxBodies, static_cast<std::int64_t>(shapes.Count()),
                     static_cast<std::int64_t>(shapes.SphereCount()), w.clumps);
  }
  w.clumps.count = w.plan.clumps ? static_cast<std::int64_t>(scene.bodies.size()) : 0;
  LayoutWallStore(arena, scene, w.walls);
  LayoutWallCandidates(arena, wallCount, cap.maxSpheres, w.wallCandidates);
  LayoutMaterialTable(arena, scene, w.materials);
  LayoutCellList(arena, cap.maxSpheres, cap.maxCells, w.cells);
  LayoutPairList(arena, cap.maxPairs, w.features.recordContacts, w.pairs);
  // Everything above is the state a checkpoint holds (world_state.cpp); what follows is scratch
  // of a step: the force passes' sums rows, the rebuild's history carry, and the crossing rows
  // only on more than one thread.
  w.stateEnd = arena.Used();
  LayoutSphereSums(arena, cap.maxSpheres, w.sphereSums);
  LayoutHistoryCarry(arena, cap.maxSpheres, cap.maxPairs, cWorkBlocks, w.historyCarry);
  if (scene.threads > 1 && !w.features.floatPairs) LayoutPairRows(arena, cap.maxPairs, w.crossingRows);
  w.permuteScratch = arena.Allocate<std::uint64_t>(w.store.capacity * cWorkBlocks);
  w.wallPartCount = arena.Allocate<std::int64_t>(static_cast<std::int64_t>(wallCount) * cWorkBlocks);
  if (w.plan.clumps) w.bodyOrder = arena.Allocate<std::int32_t>(PadToLanes(cap.maxBodies));
}

namespace {

void InitialiseSpheres(WorldImpl& w, const SceneDesc& scene, double& minRadius, double& maxRadius) {
  ParticleStore& store = w.store;
  for (std::int64_t i = 0; i < w.bodyCount; ++i) {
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

/// Row t of the template table from template t, its component spheres from row `firstRow` on.
void CopyTemplate(ClumpTemplateTable& table, const ClumpTemplates::Template& from, std::int64_t t,
                  std::int64_t firstRow) {
  const MassProperties& props = from.props;
  double* inverse = table.inverseRows + cTemplateRow * t;
  inverse[0] = 1.0 / props.mass;
  for (int k = 0; k < 3; ++k) inverse[1 + k] = 1.0 / props.inertia[k];
  table.mass[t] = props.mass;
  table.frameW[t] = props.principalToInput.w, table.frameX[t] = props.principalToInput.x;
  table.frameY[t] = props.principalToInput.y, table.frameZ[t] = props.principalToInput.z;
  const Quat toPrincipal = Conjugate(props.principalToInput);
  double bound = 0.0;
  double* row = table.sphereRows + cTemplateRow * firstRow;
  for (const ClumpSphere& c : from.shape) {
    const Vec3 off =
        Rotate(toPrincipal, {c.offset.x - props.centre.x, c.offset.y - props.centre.y, c.offset.z - props.centre.z});
    row[0] = off.x, row[1] = off.y, row[2] = off.z, row[3] = c.radius;
    bound = std::fmax(bound, std::sqrt(off.x * off.x + off.y * off.y + off.z * off.z) + c.radius);
    row += cTemplateRow;
  }
  table.boundRadius[t] = bound;
}

/// The component spheres of body b (of mass `mass`, its shape's spheres from template row
/// `firstRow` on) from sphere slot `first` on.
void InitialiseClumpSpheres(WorldImpl& w, const std::vector<ClumpSphere>& shape, double mass, int material,
                            std::int64_t b, std::int32_t first, std::int64_t firstRow, double& minRadius,
                            double& maxRadius) {
  ParticleStore& store = w.store;
  for (std::size_t k = 0; k < shape.size(); ++k) {
    const auto sphere = static_cast<std::int32_t>(first + static_cast<std::int64_t>(k));
    const double radius = shape[k].radius;
    store.component[sphere] = static_cast<std::int32_t>(firstRow + static_cast<std::int64_t>(k));
    store.radius[sphere] = radius;
    // Contacts see the body's mass (m* of docs/design.md section 1); inertia lives on the body.
    store.mass[sphere] = mass;
    store.invMass[sphere] = 1.0 / mass;
    store.invInertia[sphere] = 0.0;
    store.material[sphere] = material;
    store.id[sphere] = sphere;
    store.slotOf[sphere] = sphere;
    store.owner[sphere] = static_cast<std::int32_t>(b);
    minRadius = std::fmin(minRadius, radius);
    maxRadius = std::fmax(maxRadius, radius);
  }
}

/// Body b's pose and velocities in its principal frame.
void InitialiseClumpBody(ClumpStore& clumps, const BodyDesc& desc, const MassProperties& props, std::int64_t b) {
  // Principal frame: world orientation q = q_scene * q_principal; centre of mass in the world.
  const Quat sceneQ = Normalised(desc.orientation);
  const Quat q = Normalised(Multiply(sceneQ, props.principalToInput));
  const Vec3 com = Rotate(sceneQ, props.centre);
  clumps.posX[b] = desc.position.x + com.x, clumps.posY[b] = desc.position.y + com.y;
  clumps.posZ[b] = desc.position.z + com.z;
  clumps.velX[b] = desc.velocity.x, clumps.velY[b] = desc.velocity.y, clumps.velZ[b] = desc.velocity.z;
  clumps.qW[b] = q.w, clumps.qX[b] = q.x, clumps.qY[b] = q.y, clumps.qZ[b] = q.z;
  // L_body = I (R^T omega_world).
  const Vec3 wBody = Rotate(Conjugate(q), desc.angularVelocity);
  clumps.momX[b] = props.inertia[0] * wBody.x, clumps.momY[b] = props.inertia[1] * wBody.y;
  clumps.momZ[b] = props.inertia[2] * wBody.z;
  clumps.angX[b] = desc.angularVelocity.x, clumps.angY[b] = desc.angularVelocity.y;
  clumps.angZ[b] = desc.angularVelocity.z;
  clumps.id[b] = static_cast<std::int32_t>(b);
  clumps.slotOf[b] = static_cast<std::int32_t>(b);
}

/// The templates registered as the bodies name them (each new one copied into the table, its
/// spheres after the last one's), and every body and its spheres pointed at theirs.
void InitialiseClumps(WorldImpl& w, const SceneDesc& scene, double& minRadius, double& maxRadius) {
  ClumpTemplates templates;
  std::vector<std::int64_t> firstRow;  // of each template in the table's sphere rows
  std::vector<ClumpSphere> single;
  std::int32_t sphere = 0;
  for (std::int64_t b = 0; b < w.bodyCount; ++b) {
    const BodyDesc& desc = scene.bodies[static_cast<std::size_t>(b)];
    const std::vector<ClumpSphere>& shape = ShapeOf(desc, single);
    const double density = scene.materials[static_cast<std::size_t>(desc.material)].density;
    const std::size_t t = templates.Register(shape, desc.material, density);
    if (t == firstRow.size()) {
      firstRow.push_back(t == 0 ? 0 : firstRow.back() + static_cast<std::int64_t>(templates[t - 1].shape.size()));
      CopyTemplate(w.clumps.templates, templates[t], static_cast<std::int64_t>(t), firstRow.back());
    }
    const MassProperties& props = templates[t].props;
    InitialiseClumpBody(w.clumps, desc, props, b);
    w.clumps.templateOf[b] = static_cast<std::int32_t>(t);
    w.clumps.firstSphere[b] = sphere;
    w.clumps.sphereCount[b] = static_cast<std::int32_t>(shape.size());
    InitialiseClumpSpheres(w, shape, props.mass, desc.material, b, sphere, firstRow[t], minRadius, maxRadius);
    sphere += static_cast<std::int32_t>(shape.size());
  }
  DEM_ASSERT(static_cast<std::int64_t>(templates.Count()) == w.clumps.templates.count);
}

}  // namespace

StepStatus InitialiseWorld(WorldImpl& w, const SceneDesc& scene) {
  w.bodyCount = static_cast<std::int64_t>(scene.bodies.size());
  double minRadius = INFINITY, maxRadius = 0.0;
  if (w.plan.clumps) InitialiseClumps(w, scene, minRadius, maxRadius);
  else InitialiseSpheres(w, scene, minRadius, maxRadius);
  w.features.alikeSpheres = SpheresAlike(w.store);
  w.gravity = scene.gravity;
  w.dt = SceneTimeStep(scene);
  w.skin = scene.skin > 0.0 ? scene.skin : (w.bodyCount > 0 ? 0.2 * minRadius : 0.0);
  w.cells.cellSize = w.bodyCount > 0 ? 2.0 * maxRadius + w.skin : 1.0;
  w.resortEvery = scene.resortEvery > 0 ? scene.resortEvery : 1;
  w.time = 0.0;
  w.steps = 0;
  for (int k = 0; k <= cWorkBlocks; ++k) {
    w.sphereBlock[k] = w.store.count * k / cWorkBlocks;
    w.bodyBlock[k] = w.clumps.count * k / cWorkBlocks;
  }
  w.pool.Start(scene.threads);
  w.plan = PlanSteps(w);
  if (w.plan.clumps) {
    RefreshClumpFrames(w.clumps);
    PlaceClumpSpheres(w.store, w.clumps, true, 0, w.store.count);
  }
  PackKinematicRows(w.store, 0, w.store.count);
  StepStatus status = RebuildNeighbours(w);
  if (!status.Ok()) return status;
  // The sums rows start the first force pass (WorldImpl::sphereSums), in the spheres' final slots.
  ResetSphereSums(w.store, w.SumsStart(), 0, w.store.count, w.sphereSums);
  RunStages(w, w.plan.firstForces);
  return status;
}

}  // namespace dem
