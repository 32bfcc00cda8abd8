#pragma once
/// A run's ParaView time series: at each snapshot, DIR/particles_NNNN.vtp (VTK XML polydata, one
/// vertex per sphere centre with radius, velocity, angular velocity, body and material; binary,
/// base64) and DIR/walls_NNNN.vtp (the floor patch and every tube as a mesh where it is at that
/// time), and DIR/run.pvd, the collection ParaView opens, rewritten after every snapshot so an
/// interrupted run still leaves a valid series. To see spheres: a Glyph filter, Sphere, scale
/// array "radius", scale factor 2 (the glyph's default radius is 0.5).

#include <filesystem>
#include <string>
#include <vector>

#include "dem/scene_desc.h"

namespace dem {
class World;
}

namespace repose {

class VtkSeries {
 public:
  /// `scene`: the world's scene (the bodies' materials and the walls come from it).
  VtkSeries(std::filesystem::path dir, const dem::SceneDesc& scene);

  /// Writes snapshot `index` of the world's current state and rewrites run.pvd; returns the
  /// names of the files written. Throws InputError when one cannot be written.
  std::vector<std::string> Write(int index, const dem::World& world);

  /// Lists snapshot `index`, written at `time` by the run this one resumes, in run.pvd again.
  void Adopt(int index, double time);

 private:
  std::filesystem::path mDir;
  std::vector<int> mBodyMaterial;
  std::vector<dem::WallDesc> mWalls;
  struct Entry {
    double time;
    std::string particles, walls;
  };
  std::vector<Entry> mEntries;
};

/// The particles_NNNN.vtp text of the world's current state.
std::string ParticlesVtpText(const dem::World& world, const std::vector<int>& bodyMaterial);

/// The walls_NNNN.vtp text: the walls' meshes displaced by the world's current wall offsets;
/// planes as a square patch large enough to hold every sphere's footprint.
std::string WallsVtpText(const dem::World& world, const std::vector<dem::WallDesc>& walls);

/// RFC 4648 base64 of `bytes`.
std::string Base64(const std::string& bytes);

}  // namespace repose
