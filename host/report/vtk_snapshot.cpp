#include "report/vtk_snapshot.h"

#include <charconv>
#include <cstdio>

#include "dem/world.h"
#include "report/result_json.h"

namespace repose {

namespace {

void Append(std::string& text, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  text.append(buffer, result.ptr);
}

}  // namespace

std::string VtkSnapshotText(const dem::World& world) {
  const std::int64_t n = world.SphereCount();
  std::string text = "# vtk DataFile Version 3.0\nrepose spheres at t = ";
  Append(text, world.Time());
  text += " s\nASCII\nDATASET POLYDATA\nPOINTS " + std::to_string(n) + " double\n";
  for (std::int64_t k = 0; k < n; ++k) {
    const dem::SphereState s = world.Sphere(k);
    Append(text, s.position.x), text += ' ', Append(text, s.position.y), text += ' ', Append(text, s.position.z);
    text += '\n';
  }
  text += "VERTICES " + std::to_string(n) + " " + std::to_string(2 * n) + "\n";
  for (std::int64_t k = 0; k < n; ++k) text += "1 " + std::to_string(k) + "\n";
  text += "POINT_DATA " + std::to_string(n) + "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::int64_t k = 0; k < n; ++k) Append(text, world.Sphere(k).radius), text += '\n';
  text += "SCALARS body int 1\nLOOKUP_TABLE default\n";
  for (std::int64_t k = 0; k < n; ++k) text += std::to_string(world.SphereOwner(k)) + "\n";
  text += "VECTORS velocity double\n";
  for (std::int64_t k = 0; k < n; ++k) {
    const dem::Vec3 v = world.Body(world.SphereOwner(k)).velocity;
    Append(text, v.x), text += ' ', Append(text, v.y), text += ' ', Append(text, v.z);
    text += '\n';
  }
  return text;
}

std::string WriteVtkSnapshot(const std::filesystem::path& dir, int index, const dem::World& world) {
  char name[32];
  std::snprintf(name, sizeof name, "particles_%04d.vtk", index);
  WriteFileAtomically(dir / name, VtkSnapshotText(world));
  return name;
}

}  // namespace repose
