#include "step/scene_check.h"

#include <cmath>
#include <string>

#include "dem/world.h"

namespace dem {

namespace {

[[noreturn]] void Fail(const std::string& field, const std::string& what) {
  throw SceneError(field + ": " + what);
}

std::string Indexed(const char* list, std::size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }
bool Finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

void CheckScene(const SceneDesc& scene, const Capacity& cap) {
  const int materials = static_cast<int>(scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const MaterialDesc& d = scene.materials[m];
    const std::string at = "materials." + (d.name.empty() ? std::to_string(m) : d.name);
    if (!Positive(d.shearModulus)) Fail(at + ".shear_modulus", "must be > 0");
    if (!(d.poisson >= 0.0 && d.poisson < 0.5)) Fail(at + ".poisson", "must be in [0, 0.5)");
    if (!Positive(d.density)) Fail(at + ".density", "must be > 0");
  }
  // Which material pairs can touch: bodies with bodies and bodies with walls.
  std::vector<char> bodyMaterial(static_cast<std::size_t>(materials), 0);
  std::vector<char> wallMaterial(static_cast<std::size_t>(materials), 0);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodyDesc& b = scene.bodies[i];
    const std::string at = Indexed("bodies", i);
    if (b.material < 0 || b.material >= materials) Fail(at + ".material", "no such material");
    if (b.spheres.empty() && !Positive(b.radius)) Fail(at + ".radius", "must be > 0");
    for (std::size_t k = 0; k < b.spheres.size(); ++k) {
      const ClumpSphere& s = b.spheres[k];
      if (!Positive(s.radius)) Fail(at + ".spheres[" + std::to_string(k) + "]", "radius must be > 0");
      if (!Finite(s.offset)) Fail(at + ".spheres[" + std::to_string(k) + "]", "offset must be finite");
    }
    const Quat& q = b.orientation;
    const double qq = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (!(qq > 0.0) || !std::isfinite(qq)) Fail(at + ".orientation", "must be a non-zero quaternion");
    if (!Finite(b.position)) Fail(at + ".position", "must be finite");
    if (!Finite(b.velocity)) Fail(at + ".velocity", "must be finite");
    if (!Finite(b.angularVelocity)) Fail(at + ".angular_velocity", "must be finite");
    bodyMaterial[static_cast<std::size_t>(b.material)] = 1;
  }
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
    wallMaterial[static_cast<std::size_t>(d.material)] = 1;
  }
  std::vector<char> defined(static_cast<std::size_t>(materials * materials), 0);
  for (std::size_t k = 0; k < scene.interactions.size(); ++k) {
    const InteractionDesc& it = scene.interactions[k];
    const std::string at = Indexed("interactions", k);
    if (it.materialA < 0 || it.materialA >= materials || it.materialB < 0 || it.materialB >= materials)
      Fail(at + ".materials", "no such material");
    if (!(it.restitution > 0.0 && it.restitution <= 1.0)) Fail(at + ".restitution", "must be in (0, 1]");
    if (!(it.staticFriction >= 0.0)) Fail(at + ".static_friction", "must be >= 0");
    if (!(it.rollingFriction >= 0.0)) Fail(at + ".rolling_friction", "must be >= 0");
    defined[static_cast<std::size_t>(it.materialA * materials + it.materialB)] = 1;
    defined[static_cast<std::size_t>(it.materialB * materials + it.materialA)] = 1;
  }
  auto name = [&](int m) { return scene.materials[static_cast<std::size_t>(m)].name; };
  for (int a = 0; a < materials; ++a)
    for (int b = a; b < materials; ++b) {
      const bool touch = (bodyMaterial[a] && bodyMaterial[b]) || (bodyMaterial[a] && wallMaterial[b]) ||
                         (wallMaterial[a] && bodyMaterial[b]);
      if (touch && !defined[static_cast<std::size_t>(a * materials + b)])
        Fail("interactions", "no entry for the material pair [\"" + name(a) + "\", \"" + name(b) + "\"]");
    }
  if (!(scene.dt >= 0.0) || !std::isfinite(scene.dt)) Fail("simulation.dt", "must be > 0");
  if (scene.dt == 0.0 && !Positive(scene.dtRayleighFraction))
    Fail("simulation.dt_rayleigh_fraction", "must be > 0");
  if (!(scene.skin >= 0.0)) Fail("simulation.skin", "must be >= 0");
  if (!Finite(scene.gravity)) Fail("simulation.gravity", "must be finite");
  if (scene.rollingLever == ERollingLever::Body && scene.precision == EPrecision::Float)
    Fail("model.rolling_lever", "\"body\" is implemented for simulation.precision = \"double\" only");
  if (scene.rollingModel == ERollingModel::RelativeSpin && scene.precision == EPrecision::Float)
    Fail("model.rolling", "\"liggghts_cdt\" is implemented for simulation.precision = \"double\" only");
  if (scene.precision == EPrecision::Float && scene.rollingNormalForce != ENormalForce::Elastic)
    Fail("model.rolling_normal_force", "\"total\" is implemented for simulation.precision = \"double\" only");
  if (scene.precision == EPrecision::Float && scene.coulombNormalForce != ENormalForce::Total)
    Fail("model.coulomb_normal_force", "\"elastic\" is implemented for simulation.precision = \"double\" only");
  if (scene.precision == EPrecision::Float && scene.dampingStep != EDampingStep::HalfStep)
    Fail("model.damping_step", "\"end_of_step\" is implemented for simulation.precision = \"double\" only");
  if (scene.rollingModel == ERollingModel::RelativeSpin && scene.rollingLever == ERollingLever::Body)
    Fail("model.rolling_lever", "\"body\" belongs to model.rolling = \"edem_cdt\" (\"liggghts_cdt\" takes R*)");

  std::int64_t spheres = 0;
  for (const BodyDesc& b : scene.bodies) spheres += b.spheres.empty() ? 1 : static_cast<std::int64_t>(b.spheres.size());
  const auto bodies = static_cast<std::int64_t>(scene.bodies.size());
  if (cap.maxSpheres < spheres) Fail("capacity.maxSpheres", "is " + std::to_string(cap.maxSpheres) + ", need " + std::to_string(spheres));
  if (cap.maxBodies < bodies) Fail("capacity.maxBodies", "is " + std::to_string(cap.maxBodies) + ", need " + std::to_string(bodies));
  if (cap.maxWalls < static_cast<std::int64_t>(scene.walls.size()))
    Fail("capacity.maxWalls", "is " + std::to_string(cap.maxWalls) + ", need " + std::to_string(scene.walls.size()));
  if (spheres >= (std::int64_t{1} << 31)) Fail("bodies", "more than 2^31 spheres");
  if (cap.maxPairs < 0 || cap.maxCells < 0) Fail("capacity", "counts must be >= 0");
  if (cap.maxPairs >= (std::int64_t{1} << 31))
    Fail("capacity.maxPairs", "is " + std::to_string(cap.maxPairs) + ", must be below 2^31 (32-bit pair indices)");
}

}  // namespace dem
