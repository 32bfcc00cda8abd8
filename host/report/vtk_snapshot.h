#pragma once
/// Particle snapshots that ParaView opens: legacy VTK polydata, one point per sphere centre, with
/// its radius, its body's id and its body's velocity as point data (use a Glyph filter with
/// "radius" as the scale array to see spheres).

#include <filesystem>
#include <string>

namespace dem {
class World;
}

namespace repose {

/// The snapshot text of the world's current state.
std::string VtkSnapshotText(const dem::World& world);

/// Writes DIR/particles_<index>.vtk atomically and returns its file name.
std::string WriteVtkSnapshot(const std::filesystem::path& dir, int index, const dem::World& world);

}  // namespace repose
