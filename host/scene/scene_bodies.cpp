// [[bodies]] and [[walls]]: the explicit contents of a verification scene.

#include <cmath>

#include "scene/scene_sections.h"
#include "scene/toml_reader.h"

namespace repose::detail {

namespace {

/// Smallest length a direction or quaternion may have before it is called zero (normalising a
/// near-zero vector would amplify rounding into an arbitrary direction).
constexpr double cMinDirectionLength = 1.0e-12;

dem::Vec3 UnitVector(TableReader& reader, std::string_view key, dem::Vec3 v) {
  const double components[3] = {v.x, v.y, v.z};
  const double length = SafeLength(components, 3);
  if (!(length > cMinDirectionLength))
    Fail(reader.KeyPath(key), "must be non-zero (length > 1e-12), got " + DescribeValue(*reader.Node(key)));
  return {v.x / length, v.y / length, v.z / length};
}

const toml::table& Entry(const toml::array& array, std::size_t i, const std::string& path, std::string_view header) {
  const toml::table* table = array.get(i)->as_table();
  if (table == nullptr) Fail(path, "must be a table ([[" + std::string(header) + "]]), got " + DescribeValue(*array.get(i)));
  return *table;
}

dem::BodyDesc ReadBody(const toml::table& table, const std::string& path, const dem::SceneDesc& scene) {
  TableReader reader(table, path);
  dem::BodyDesc body;
  body.material = MaterialIndex(scene, reader.RequiredString("material"), reader.KeyPath("material"));

  const std::optional<double> radius = reader.Number("radius");
  const toml::array* spheres = reader.Array("spheres");
  if (radius && spheres) Fail(reader.KeyPath("spheres"), "give radius (one sphere) or spheres (a clump), not both");
  if (!radius && !spheres) Fail(path, "needs radius (one sphere) or spheres = [[x, y, z, r], ...] (a clump)");
  if (radius) {
    CheckPositive(reader.KeyPath("radius"), *radius);
    body.radius = *radius;
  } else {
    body.spheres = ReadClumpSpheres(*spheres, reader.KeyPath("spheres"));
  }

  body.position = reader.RequiredVector("position");
  body.velocity = reader.Vector("velocity").value_or(dem::Vec3{});
  body.angularVelocity = reader.Vector("angular_velocity").value_or(dem::Vec3{});
  if (const std::optional<dem::Quat> q = reader.Quaternion("orientation")) {
    const double components[4] = {q->w, q->x, q->y, q->z};
    const double length = SafeLength(components, 4);
    if (!(length > cMinDirectionLength)) {
      Fail(reader.KeyPath("orientation"), "must be a non-zero quaternion [w, x, y, z] (length > 1e-12), got " +
                                              DescribeValue(*reader.Node("orientation")));
    }
    body.orientation = {q->w / length, q->x / length, q->y / length, q->z / length};
  }
  reader.RejectUnknown();
  return body;
}

dem::WallMotion ReadMotion(const toml::table& table, const std::string& path) {
  TableReader reader(table, path);
  dem::WallMotion motion;
  motion.start = reader.Number("start").value_or(motion.start);
  CheckNonNegative(reader.KeyPath("start"), motion.start);
  motion.velocity = reader.RequiredVector("velocity");
  reader.RejectUnknown();
  return motion;
}

dem::WallDesc ReadWall(const toml::table& table, const std::string& path, const dem::SceneDesc& scene) {
  TableReader reader(table, path);
  dem::WallDesc wall;
  const std::string type = reader.RequiredString("type");
  wall.material = MaterialIndex(scene, reader.RequiredString("material"), reader.KeyPath("material"));
  if (const toml::table* motion = reader.Table("motion")) {
    wall.moving = true;
    wall.motion = ReadMotion(*motion, reader.KeyPath("motion"));
  }
  if (type == "plane") {
    wall.type = dem::EWallType::Plane;
    wall.point = reader.Vector("point").value_or(dem::Vec3{});
    wall.normal = UnitVector(reader, "normal", reader.RequiredVector("normal"));
    reader.RejectUnknown("a plane wall takes type, material, point, normal, motion");
  } else if (type == "cylinder") {
    wall.type = dem::EWallType::Cylinder;
    wall.base = reader.Vector("base").value_or(dem::Vec3{});
    wall.axis = UnitVector(reader, "axis", reader.Vector("axis").value_or(dem::Vec3{0.0, 1.0, 0.0}));
    wall.radius = reader.RequiredNumber("radius");
    CheckPositive(reader.KeyPath("radius"), wall.radius);
    wall.height = reader.RequiredNumber("height");
    CheckPositive(reader.KeyPath("height"), wall.height);
    reader.RejectUnknown("a cylinder wall takes type, material, base, axis, radius, height, motion");
  } else {
    Fail(reader.KeyPath("type"), "must be \"plane\" or \"cylinder\", got " + DescribeValue(*reader.Node("type")));
  }
  return wall;
}

}  // namespace

std::vector<dem::ClumpSphere> ReadClumpSpheres(const toml::array& spheres, const std::string& path) {
  if (spheres.empty()) Fail(path, "must list at least one sphere [x, y, z, r]");
  std::vector<dem::ClumpSphere> result;
  for (std::size_t s = 0; s < spheres.size(); ++s) {
    const std::string spherePath = IndexPath(path, s);
    const std::vector<double> v = NumberArray(*spheres.get(s), spherePath, 4);
    if (!(v[3] > 0.0)) Fail(spherePath, "radius (4th number) must be > 0, got " + DescribeValue(*spheres.get(s)));
    result.push_back({dem::Vec3{v[0], v[1], v[2]}, v[3]});
  }
  return result;
}

void ReadBodies(const toml::array* bodies, dem::SceneDesc& outScene) {
  if (bodies == nullptr) return;
  for (std::size_t i = 0; i < bodies->size(); ++i) {
    const std::string path = IndexPath("bodies", i);
    outScene.bodies.push_back(ReadBody(Entry(*bodies, i, path, "bodies"), path, outScene));
  }
}

void ReadWalls(const toml::array* walls, dem::SceneDesc& outScene) {
  if (walls == nullptr) return;
  for (std::size_t i = 0; i < walls->size(); ++i) {
    const std::string path = IndexPath("walls", i);
    outScene.walls.push_back(ReadWall(Entry(*walls, i, path, "walls"), path, outScene));
  }
}

}  // namespace repose::detail
