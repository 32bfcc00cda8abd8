// CheckScene: a SceneDesc against what the kernel can build. The messages name the fields of
// dem::SceneDesc and dem::Capacity (SceneDesc::bodies[3].radius, SceneDesc::rollingLever): the
// kernel knows no scene file, and a host that reads one names its own keys before it calls here.
#include "step/scene_check.h"

#include <cmath>
#include <string>

#include "dem/scene_desc.h"

namespace dem {

namespace {

[[noreturn]] void Fail(const std::string& field, const std::string& what) {
  throw SceneError(field + ": " + what);
}

std::string Indexed(const char* list, std::size_t i) {
  return std::string("SceneDesc::") + list + "[" + std::to_string(i) + "]";
}

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }
bool Finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// Which materials the bodies and the walls use: the pairs of them that can touch need an interaction.
struct MaterialUse {
  std::vector<char> body, wall;
};

void CheckMaterials(const SceneDesc& scene) {
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const MaterialDesc& d = scene.materials[m];
    const std::string at = Indexed("materials", m) + (d.name.empty() ? "" : " (\"" + d.name + "\")");
    if (!Positive(d.shearModulus)) Fail(at + ".shearModulus", "must be > 0");
    if (!(d.poisson >= 0.0 && d.poisson < 0.5)) Fail(at + ".poisson", "must be in [0, 0.5)");
    if (!Positive(d.density)) Fail(at + ".density", "must be > 0");
  }
}

void CheckBodies(const SceneDesc& scene, MaterialUse& ioUse) {
  const int materials = static_cast<int>(scene.materials.size());
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodyDesc& b = scene.bodies[i];
    const std::string at = Indexed("bodies", i);
    if (b.material < 0 || b.material >= materials) Fail(at + ".material", "no such material");
    if (b.spheres.empty() && !Positive(b.radius)) Fail(at + ".radius", "must be > 0");
    for (std::size_t k = 0; k < b.spheres.size(); ++k) {
      const ClumpSphere& s = b.spheres[k];
      const std::string sphere = at + ".spheres[" + std::to_string(k) + "]";
      if (!Positive(s.radius)) Fail(sphere + ".radius", "must be > 0");
      if (!Finite(s.offset)) Fail(sphere + ".offset", "must be finite");
    }
    const Quat& q = b.orientation;
    const double qq = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (!(qq > 0.0) || !std::isfinite(qq)) Fail(at + ".orientation", "must be a non-zero quaternion");
    if (!Finite(b.position)) Fail(at + ".position", "must be finite");
    if (!Finite(b.velocity)) Fail(at + ".velocity", "must be finite");
    if (!Finite(b.angularVelocity)) Fail(at + ".angularVelocity", "must be finite");
    ioUse.body[static_cast<std::size_t>(b.material)] = 1;
  }
}

void CheckWalls(const SceneDesc& scene, MaterialUse& ioUse) {
  const int materials = static_cast<int>(scene.materials.size());
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    const WallDesc& d = scene.walls[w];
    const std::string at = Indexed("walls", w);
    if (d.material < 0 || d.material >= materials) Fail(at + ".material", "no such material");
    const Vec3& dir = d.type == EWallType::Plane ? d.normal : d.axis;
    if (!Finite(dir) || dir.x * dir.x + dir.y * dir.y + dir.z * dir.z == 0.0)
      Fail(at + (d.type == EWallType::Plane ? ".normal" : ".axis"), "must be a non-zero vector");
    if (d.type == EWallType::Cylinder) {
      if (!Positive(d.radius)) Fail(at + ".radius", "must be > 0");
      if (!Positive(d.height)) Fail(at + ".height", "must be > 0");
    }
    ioUse.wall[static_cast<std::size_t>(d.material)] = 1;
  }
}

void CheckInteractions(const SceneDesc& scene, const MaterialUse& use) {
  const int materials = static_cast<int>(scene.materials.size());
  std::vector<char> defined(static_cast<std::size_t>(materials * materials), 0);
  for (std::size_t k = 0; k < scene.interactions.size(); ++k) {
    const InteractionDesc& it = scene.interactions[k];
    const std::string at = Indexed("interactions", k);
    if (it.materialA < 0 || it.materialA >= materials) Fail(at + ".materialA", "no such material");
    if (it.materialB < 0 || it.materialB >= materials) Fail(at + ".materialB", "no such material");
    if (!(it.restitution > 0.0 && it.restitution <= 1.0)) Fail(at + ".restitution", "must be in (0, 1]");
    if (!(it.staticFriction >= 0.0)) Fail(at + ".staticFriction", "must be >= 0");
    if (!(it.rollingFriction >= 0.0)) Fail(at + ".rollingFriction", "must be >= 0");
    defined[static_cast<std::size_t>(it.materialA * materials + it.materialB)] = 1;
    defined[static_cast<std::size_t>(it.materialB * materials + it.materialA)] = 1;
  }
  auto name = [&](int m) { return scene.materials[static_cast<std::size_t>(m)].name; };
  for (int a = 0; a < materials; ++a)
    for (int b = a; b < materials; ++b) {
      const bool touch = (use.body[a] && use.body[b]) || (use.body[a] && use.wall[b]) || (use.wall[a] && use.body[b]);
      if (touch && !defined[static_cast<std::size_t>(a * materials + b)])
        Fail("SceneDesc::interactions", "no entry for the material pair (\"" + name(a) + "\", \"" + name(b) + "\")");
    }
}

/// The step's settings, and the choices of the contact law that only its double arithmetic has.
void CheckStepAndLaw(const SceneDesc& scene) {
  if (!(scene.dt >= 0.0) || !std::isfinite(scene.dt)) Fail("SceneDesc::dt", "must be > 0");
  if (scene.dt == 0.0 && !Positive(scene.dtRayleighFraction)) Fail("SceneDesc::dtRayleighFraction", "must be > 0");
  if (!(scene.skin >= 0.0)) Fail("SceneDesc::skin", "must be >= 0");
  if (!Finite(scene.gravity)) Fail("SceneDesc::gravity", "must be finite");
  const bool single = scene.precision == EPrecision::Float;
  const std::string doubleOnly = " is implemented for SceneDesc::precision = EPrecision::Double only";
  if (single && scene.rollingLever == ERollingLever::Body)
    Fail("SceneDesc::rollingLever", "ERollingLever::Body" + doubleOnly);
  if (single && scene.rollingModel == ERollingModel::RelativeSpin)
    Fail("SceneDesc::rollingModel", "ERollingModel::RelativeSpin" + doubleOnly);
  if (single && scene.rollingNormalForce != ENormalForce::Elastic)
    Fail("SceneDesc::rollingNormalForce", "ENormalForce::Total" + doubleOnly);
  if (single && scene.coulombNormalForce != ENormalForce::Total)
    Fail("SceneDesc::coulombNormalForce", "ENormalForce::Elastic" + doubleOnly);
  if (single && scene.dampingStep != EDampingStep::HalfStep)
    Fail("SceneDesc::dampingStep", "EDampingStep::EndOfStep" + doubleOnly);
  if (scene.rollingModel == ERollingModel::RelativeSpin && scene.rollingLever == ERollingLever::Body)
    Fail("SceneDesc::rollingLever",
         "ERollingLever::Body belongs to ERollingModel::OwnSpin (ERollingModel::RelativeSpin takes R*)");
}

void CheckCapacity(const SceneDesc& scene, const Capacity& cap) {
  std::int64_t spheres = 0;
  for (const BodyDesc& b : scene.bodies) spheres += b.spheres.empty() ? 1 : static_cast<std::int64_t>(b.spheres.size());
  const auto bodies = static_cast<std::int64_t>(scene.bodies.size());
  const auto walls = static_cast<std::int64_t>(scene.walls.size());
  const auto need = [](const char* field, std::int64_t has, std::int64_t needed) {
    if (has < needed) Fail(field, "is " + std::to_string(has) + ", need " + std::to_string(needed));
  };
  need("Capacity::maxSpheres", cap.maxSpheres, spheres);
  need("Capacity::maxBodies", cap.maxBodies, bodies);
  need("Capacity::maxWalls", cap.maxWalls, walls);
  if (spheres >= (std::int64_t{1} << 31)) Fail("SceneDesc::bodies", "more than 2^31 spheres");
  if (cap.maxPairs < 0 || cap.maxCells < 0) Fail("Capacity", "counts must be >= 0");
  if (cap.maxPairs >= (std::int64_t{1} << 31))
    Fail("Capacity::maxPairs", "is " + std::to_string(cap.maxPairs) + ", must be below 2^31 (32-bit pair indices)");
}

}  // namespace

void CheckScene(const SceneDesc& scene, const Capacity& cap) {
  const auto materials = scene.materials.size();
  MaterialUse use{std::vector<char>(materials, 0), std::vector<char>(materials, 0)};
  CheckMaterials(scene);
  CheckBodies(scene, use);
  CheckWalls(scene, use);
  CheckInteractions(scene, use);
  CheckStepAndLaw(scene);
  CheckCapacity(scene, cap);
}

}  // namespace dem
