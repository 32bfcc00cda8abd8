#pragma once
/// `repose pile DUMP`: the angle of repose of another code's final state by our pile rule
/// (repose_angle.h), for the cross-code check against LIGGGHTS (bench/peers/liggghts/).

#include <string>
#include <vector>

#include "repose/repose_angle.h"

namespace repose {

/// The spheres of the last snapshot of a LIGGGHTS (LAMMPS) text dump whose ATOMS columns include
/// x, y, z and radius; each sphere is its own grain unless the dump has a `mol` column (a
/// multisphere body id), whose distinct values then number the grains in order of appearance.
/// Throws InputError naming the file and line of anything it cannot read.
std::vector<PileSphere> ReadDumpSpheres(const std::string& path, std::int64_t& outGrains);

struct PileOptions {
  std::string dumpPath;
  std::string scenePath;               ///< empty: the paper's scene
  std::vector<std::string> overrides;  ///< --set KEY=VALUE on that scene
};

/// The command: measures DUMP with the pile gap ratio of the scene (the paper's, or SCENE with
/// overrides) and prints the angles as one JSON object. Returns the exit code.
int RunPile(const PileOptions& options);

}  // namespace repose
