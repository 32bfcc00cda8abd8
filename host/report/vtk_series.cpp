// VTK XML PolyData, "binary" format: each DataArray holds base64 of a UInt32 byte count followed
// by the raw little-endian values (VTK's header_type="UInt32", no compression). Binary, not ASCII,
// so that a 20,000-sphere snapshot is a few MB and loads at once.

#include "report/vtk_series.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>

#include "common/files.h"
#include "dem/world.h"

namespace repose {

namespace {

namespace fs = std::filesystem;

constexpr int cTubeSegments = 64;  ///< facets around a tube

template <class T>
void Put(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

/// One <DataArray> of `type` ("Float64", "Int64", "Int32") with `components`, from raw values.
std::string DataArray(const char* type, const std::string& name, int components, const std::string& raw) {
  std::string header;
  Put(header, static_cast<std::uint32_t>(raw.size()));
  std::string xml = "<DataArray type=\"" + std::string(type) + "\"";
  if (!name.empty()) xml += " Name=\"" + name + "\"";
  if (components > 1) xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
  // Header and data are encoded separately, as VTK reads them (two base64 blocks, each padded).
  return xml + " format=\"binary\">" + Base64(header) + Base64(raw) + "</DataArray>\n";
}

struct Mesh {
  std::vector<dem::Vec3> points;
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::int32_t> wall;  ///< per polygon: its wall index
  void Quad(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, int w) {
    connectivity.insert(connectivity.end(), {a, b, c, d});
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    wall.push_back(w);
  }
};

dem::Vec3 Add(dem::Vec3 a, dem::Vec3 b, double s = 1.0) { return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z}; }
dem::Vec3 Cross(dem::Vec3 a, dem::Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
dem::Vec3 Unit(dem::Vec3 a) {
  const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return n > 0.0 ? dem::Vec3{a.x / n, a.y / n, a.z / n} : dem::Vec3{1.0, 0.0, 0.0};
}

/// Two unit vectors spanning the plane normal to `n`.
void Tangents(dem::Vec3 n, dem::Vec3& t1, dem::Vec3& t2) {
  n = Unit(n);
  t1 = Unit(Cross(n, std::fabs(n.x) < 0.9 ? dem::Vec3{1.0, 0.0, 0.0} : dem::Vec3{0.0, 1.0, 0.0}));
  t2 = Cross(n, t1);
}

std::string PolyDataHead(std::int64_t points, const char* cells, std::int64_t count) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt32\">\n<PolyData>\n<Piece NumberOfPoints=\"" + std::to_string(points) +
         "\" NumberOfVerts=\"" + std::string(cells[0] == 'V' ? std::to_string(count) : "0") +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
         std::string(cells[0] == 'P' ? std::to_string(count) : "0") + "\">\n";
}

std::string PointsArray(const std::vector<dem::Vec3>& points) {
  std::string raw;
  for (const dem::Vec3& p : points) Put(raw, p.x), Put(raw, p.y), Put(raw, p.z);
  return "<Points>\n" + DataArray("Float64", "Points", 3, raw) + "</Points>\n";
}

std::string Cells(const char* tag, const std::vector<std::int64_t>& connectivity, const std::vector<std::int64_t>& offsets) {
  std::string c, o;
  for (const std::int64_t v : connectivity) Put(c, v);
  for (const std::int64_t v : offsets) Put(o, v);
  // Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string temporaries.
  std::string xml(1, '<');
  xml += tag;
  xml += ">\n";
  xml += DataArray("Int64", "connectivity", 1, c);
  xml += DataArray("Int64", "offsets", 1, o);
  xml += "</";
  xml += tag;
  xml += ">\n";
  return xml;
}

const char* cTail = "</Piece>\n</PolyData>\n</VTKFile>\n";

}  // namespace

std::string Base64(const std::string& bytes) {
  static const char* cAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto b = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])); };
    const std::uint32_t v = (b(i) << 16) | (b(i + 1) << 8) | b(i + 2);
    out += cAlphabet[(v >> 18) & 63], out += cAlphabet[(v >> 12) & 63], out += cAlphabet[(v >> 6) & 63],
        out += cAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    const std::uint32_t v = (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16) |
                            (i + 1 < bytes.size() ? static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 : 0u);
    out += cAlphabet[(v >> 18) & 63], out += cAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? cAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string ParticlesVtpText(const dem::World& world, const std::vector<int>& bodyMaterial) {
  const std::int64_t n = world.SphereCount();
  std::vector<dem::Vec3> points;
  std::string radius, velocity, spin, body, material;
  std::vector<std::int64_t> connectivity, offsets;
  for (std::int64_t k = 0; k < n; ++k) {
    const dem::SphereState s = world.Sphere(k);
    const dem::BodyState b = world.Body(s.body);
    points.push_back(s.position);
    Put(radius, s.radius);
    Put(velocity, b.velocity.x), Put(velocity, b.velocity.y), Put(velocity, b.velocity.z);
    Put(spin, b.angularVelocity.x), Put(spin, b.angularVelocity.y), Put(spin, b.angularVelocity.z);
    Put(body, static_cast<std::int64_t>(s.body));
    const std::size_t id = static_cast<std::size_t>(s.body);
    Put(material, static_cast<std::int32_t>(id < bodyMaterial.size() ? bodyMaterial[id] : -1));
    connectivity.push_back(k);
    offsets.push_back(k + 1);
  }
  std::string xml = PolyDataHead(n, "Verts", n);
  xml += "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n" + DataArray("Float64", "radius", 1, radius) +
         DataArray("Float64", "velocity", 3, velocity) + DataArray("Float64", "angular_velocity", 3, spin) +
         DataArray("Int64", "body", 1, body) + DataArray("Int32", "material", 1, material) + "</PointData>\n";
  xml += PointsArray(points) + Cells("Verts", connectivity, offsets);
  return xml + cTail;
}

std::string WallsVtpText(const dem::World& world, const std::vector<dem::WallDesc>& walls) {
  Mesh mesh;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const dem::WallDesc& wall = walls[w];
    const dem::Vec3 offset = world.WallOffset(static_cast<int>(w));
    const auto first = static_cast<std::int64_t>(mesh.points.size());
    if (wall.type == dem::EWallType::Plane) {
      dem::Vec3 t1, t2;
      Tangents(wall.normal, t1, t2);
      const dem::Vec3 centre = Add(wall.point, offset);
      double half = 0.05;  // a patch that holds every sphere's footprint on the plane
      for (std::int64_t k = 0; k < world.SphereCount(); ++k) {
        const dem::Vec3 d = Add(world.Sphere(k).position, centre, -1.0);
        half = std::max({half, 1.1 * std::fabs(d.x * t1.x + d.y * t1.y + d.z * t1.z),
                         1.1 * std::fabs(d.x * t2.x + d.y * t2.y + d.z * t2.z)});
      }
      for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
        mesh.points.push_back(Add(Add(centre, t1, a * half), t2, b * half));
      }
      mesh.Quad(first, first + 1, first + 2, first + 3, static_cast<int>(w));
    } else {
      dem::Vec3 t1, t2;
      Tangents(wall.axis, t1, t2);
      const dem::Vec3 base = Add(wall.base, offset), top = Add(base, Unit(wall.axis), wall.height);
      for (int k = 0; k < cTubeSegments; ++k) {
        const double phi = 2.0 * std::numbers::pi * k / cTubeSegments;
        const double c = wall.radius * std::cos(phi), s = wall.radius * std::sin(phi);
        const dem::Vec3 around{c * t1.x + s * t2.x, c * t1.y + s * t2.y, c * t1.z + s * t2.z};
        mesh.points.push_back(Add(base, around));
        mesh.points.push_back(Add(top, around));
      }
      for (int k = 0; k < cTubeSegments; ++k) {
        const std::int64_t a = first + 2 * k, b = first + 2 * ((k + 1) % cTubeSegments);
        mesh.Quad(a, b, b + 1, a + 1, static_cast<int>(w));
      }
    }
  }
  std::string wallIds;
  for (const std::int32_t w : mesh.wall) Put(wallIds, w);
  std::string xml = PolyDataHead(static_cast<std::int64_t>(mesh.points.size()), "Polys",
                                 static_cast<std::int64_t>(mesh.offsets.size()));
  xml += "<CellData Scalars=\"wall\">\n" + DataArray("Int32", "wall", 1, wallIds) + "</CellData>\n";
  xml += PointsArray(mesh.points) + Cells("Polys", mesh.connectivity, mesh.offsets);
  return xml + cTail;
}

VtkSeries::VtkSeries(fs::path dir, const dem::SceneDesc& scene) : mDir(std::move(dir)), mWalls(scene.walls) {
  for (const dem::BodyDesc& b : scene.bodies) mBodyMaterial.push_back(b.material);
}

namespace {

std::string Numbered(const char* stem, int index) {
  char name[40];
  std::snprintf(name, sizeof name, "%s_%04d.vtp", stem, index);
  return name;
}

}  // namespace

void VtkSeries::Adopt(int index, double time) {
  mEntries.push_back({time, Numbered("particles", index), Numbered("walls", index)});
}

std::vector<std::string> VtkSeries::Write(int index, const dem::World& world) {
  const std::string particles = Numbered("particles", index), walls = Numbered("walls", index);
  WriteFileAtomically(mDir / particles, ParticlesVtpText(world, mBodyMaterial));
  WriteFileAtomically(mDir / walls, WallsVtpText(world, mWalls));
  mEntries.push_back({world.Time(), particles, walls});
  std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                    "<Collection>\n";
  for (const Entry& e : mEntries) {
    char time[40];
    std::snprintf(time, sizeof time, "%.17g", e.time);
    pvd += "<DataSet timestep=\"" + std::string(time) + "\" part=\"0\" file=\"" + e.particles + "\"/>\n";
    pvd += "<DataSet timestep=\"" + std::string(time) + "\" part=\"1\" file=\"" + e.walls + "\"/>\n";
  }
  pvd += "</Collection>\n</VTKFile>\n";
  WriteFileAtomically(mDir / "run.pvd", pvd);
  return {particles, walls};
}

}  // namespace repose
