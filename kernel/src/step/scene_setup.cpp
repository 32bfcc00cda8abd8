// Scene-level helpers of the public interface: time step, default capacity, status text.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "dem/capacity.h"
#include "dem/scene_desc.h"
#include "dem/step_status.h"
#include "dem/world.h"

namespace dem {

double RayleighTimeStep(const SceneDesc& scene) {
  double step = INFINITY;
  for (const BodyDesc& b : scene.bodies) {
    const MaterialDesc& m = scene.materials[static_cast<std::size_t>(b.material)];
    // Rayleigh wave time across a sphere (docs/design.md section 2).
    auto rayleigh = [&](double r) {
      return std::numbers::pi * r * std::sqrt(m.density / m.shearModulus) / (0.1631 * m.poisson + 0.8766);
    };
    if (b.spheres.empty()) step = std::min(step, rayleigh(b.radius));
    for (const ClumpSphere& s : b.spheres) step = std::min(step, rayleigh(s.radius));
  }
  return step;
}

double SceneTimeStep(const SceneDesc& scene) {
  return scene.dt > 0.0 ? scene.dt : scene.dtRayleighFraction * RayleighTimeStep(scene);
}

Capacity CapacityForScene(const SceneDesc& scene, double pairsPerSphere) {
  std::int64_t spheres = 0;
  for (const BodyDesc& b : scene.bodies) spheres += b.spheres.empty() ? 1 : static_cast<std::int64_t>(b.spheres.size());
  return CapacityForCounts(spheres, static_cast<std::int64_t>(scene.bodies.size()),
                           static_cast<std::int64_t>(scene.walls.size()), pairsPerSphere);
}

Capacity CapacityForCounts(std::int64_t spheres, std::int64_t bodies, std::int64_t walls, double pairsPerSphere) {
  Capacity cap;
  cap.maxSpheres = spheres;
  cap.maxBodies = bodies;
  cap.maxWalls = walls;
  cap.maxPairs = std::max<std::int64_t>(64, static_cast<std::int64_t>(std::ceil(pairsPerSphere * static_cast<double>(spheres))));
  // Every occupied cell holds at least one sphere, so this bound can never be exceeded.
  cap.maxCells = std::max<std::int64_t>(1, spheres);
  return cap;
}

std::string Describe(const StepStatus& status) {
  if (status.Ok()) return "ok";
  std::string text;
  auto add = [&](const std::string& part) { text += (text.empty() ? "" : "; ") + part; };
  if (status.bits & cStepPairsFull)
    add("capacity maxPairs ran out: " + std::to_string(status.needed) + " pairs needed");
  if (status.bits & cStepCellsFull)
    add("capacity maxCells ran out: " + std::to_string(status.needed) + " cells needed");
  if (status.bits & cStepParticleLeftDomain)
    add("body " + std::to_string(status.body) + " left the domain at (" + std::to_string(status.where.x) +
        ", " + std::to_string(status.where.y) + ", " + std::to_string(status.where.z) +
        ") m: its position is not finite or more than 2^20 cells from the others");
  return text;
}

const char* BuildConfigString() {
#if defined(DEM_SIMD_AVX512)
#define DEM_SIMD_NAME "avx512"
#elif defined(DEM_SIMD_AVX2)
#define DEM_SIMD_NAME "avx2"
#else
#define DEM_SIMD_NAME "scalar"
#endif
#if defined(DEM_DETERMINISTIC)
  return "simd=" DEM_SIMD_NAME " deterministic=on fp-contract=off";
#else
  return "simd=" DEM_SIMD_NAME " deterministic=off";
#endif
}

}  // namespace dem
