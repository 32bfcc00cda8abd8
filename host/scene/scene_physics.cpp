// Checks on the physics a scene asks for, made when it is read (docs/stability.md). Each key may be
// fine on its own and the scene still meaningless: a step that outruns the grain's Rayleigh wave
// makes energy from nothing, and bodies that start deep in each other fly apart at speeds nothing
// in the scene put in. The checks that need the built scene (the step against the Hertz contact
// time, the memory) are in run/setup_checks.cpp.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "common/quat_rotate.h"
#include "common/text_format.h"
#include "scene/grain_sizes.h"
#include "scene/scene_sections.h"
#include "scene/toml_reader.h"

namespace repose::detail {

namespace {

/// The Rayleigh step the kernel uses (docs/design.md section 2) for the scene's grains: its [[bodies]],
/// or the smallest sphere of the repose test's grains (the step follows the smallest).
double GrainRayleighStep(const SceneFile& file) {
  if (!file.repose) return dem::RayleighTimeStep(file.scene);
  dem::SceneDesc grain;
  grain.materials = file.scene.materials;
  dem::BodyDesc sphere;
  sphere.material = file.repose->grainMaterial;
  sphere.radius = SmallestGrainSphere(*file.repose);
  grain.bodies.push_back(sphere);
  return dem::RayleighTimeStep(grain);
}

/// simulation.dt_rayleigh_fraction is refused above 1; an explicit dt gets the same limit.
void CheckExplicitStep(const SceneFile& file) {
  if (file.scene.dt <= 0.0) return;
  const double rayleigh = GrainRayleighStep(file);
  if (file.scene.dt > rayleigh) {
    Fail("simulation.dt", "must be <= the Rayleigh step of the grain material, T_R = " + FormatG(rayleigh, 4) +
                              " s (as dt_rayleigh_fraction <= 1), got " + FormatNumber(file.scene.dt) + " s = " +
                              FormatG(file.scene.dt / rayleigh, 3) + " T_R");
  }
}

struct PlacedSphere {
  dem::Vec3 centre;
  double radius;
  std::size_t body;
};

std::vector<PlacedSphere> PlacedSpheres(const dem::SceneDesc& scene) {
  std::vector<PlacedSphere> spheres;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const dem::BodyDesc& body = scene.bodies[b];
    if (body.spheres.empty()) spheres.push_back({body.position, body.radius, b});
    for (const dem::ClumpSphere& s : body.spheres) {
      const dem::Vec3 r = Rotate(body.orientation, s.offset);
      spheres.push_back({{body.position.x + r.x, body.position.y + r.y, body.position.z + r.z}, s.radius, b});
    }
  }
  return spheres;
}

double Dot(const dem::Vec3& a, const dem::Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
dem::Vec3 Minus(const dem::Vec3& a, const dem::Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

/// Distance from a centre to a wall at t = 0: a plane's signed distance (behind it is negative),
/// a tube's distance to its shell (the same geometry as the kernel's wall contact).
double WallDistance(const dem::WallDesc& wall, const dem::Vec3& centre) {
  if (wall.type == dem::EWallType::Plane) return Dot(Minus(centre, wall.point), wall.normal);
  const dem::Vec3 rel = Minus(centre, wall.base);
  const double along = Dot(rel, wall.axis);
  const dem::Vec3 radial{rel.x - along * wall.axis.x, rel.y - along * wall.axis.y, rel.z - along * wall.axis.z};
  const double radialGap = std::sqrt(Dot(radial, radial)) - wall.radius;
  const double beyond = along < 0.0 ? -along : (along > wall.height ? along - wall.height : 0.0);
  return std::sqrt(radialGap * radialGap + beyond * beyond);
}

/// The worst start overlap, relative to the smaller radius.
struct Overlap {
  double ratio = 0.0;
  double depth = 0.0;   ///< (unit: m)
  double radius = 0.0;  ///< the smaller radius (unit: m)
  std::size_t body = 0;
  std::size_t other = 0;  ///< the other body, or the wall index when `wall`
  bool wall = false;
};

void Offer(Overlap& ioWorst, double depth, double radius, std::size_t body, std::size_t other, bool wall) {
  if (depth / radius > ioWorst.ratio) ioWorst = {depth / radius, depth, radius, body, other, wall};
}

/// Sweep along x over the spheres sorted by their left end: each pair whose x ranges meet is
/// tested once, so a scene of many bodies costs about n log n, not n^2.
Overlap WorstOverlap(const dem::SceneDesc& scene) {
  const std::vector<PlacedSphere> spheres = PlacedSpheres(scene);
  std::vector<std::size_t> order(spheres.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto left = [&](std::size_t k) { return spheres[k].centre.x - spheres[k].radius; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return left(a) < left(b); });
  Overlap worst;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const PlacedSphere& a = spheres[order[i]];
    for (std::size_t j = i + 1; j < order.size() && left(order[j]) < a.centre.x + a.radius; ++j) {
      const PlacedSphere& b = spheres[order[j]];
      if (a.body == b.body) continue;  // the spheres of one clump may overlap: it is rigid
      const dem::Vec3 d = Minus(b.centre, a.centre);
      const double depth = a.radius + b.radius - std::sqrt(Dot(d, d));
      Offer(worst, depth, std::min(a.radius, b.radius), std::max(a.body, b.body), std::min(a.body, b.body), false);
    }
    for (std::size_t w = 0; w < scene.walls.size(); ++w)
      Offer(worst, a.radius - WallDistance(scene.walls[w], a.centre), a.radius, a.body, w, true);
  }
  return worst;
}

/// Why 1%: a settled pile's contacts overlap about 0.3% of R under a 0.25 m column of the paper's
/// grain, and bodies placed touching overlap 0; the spring energy of a 1% overlap is that of a fall
/// of about one radius, while two grains placed 1 mm apart (175%) launch the spheres at 75 m/s.
void CheckInitialOverlaps(const SceneFile& file) {
  if (file.repose || file.run.allowInitialOverlap) return;  // the repose fill never overlaps
  const Overlap worst = WorstOverlap(file.scene);
  if (!(worst.ratio > cMaxInitialOverlapRatio)) return;
  const std::string other = worst.wall ? IndexPath("walls", worst.other) : IndexPath("bodies", worst.other);
  Fail(IndexPath("bodies", worst.body) + ".position",
       "starts overlapping " + other + " by " + FormatG(worst.depth, 4) + " m = " + FormatG(worst.ratio, 3) +
           " x the smaller radius " + FormatG(worst.radius, 4) + " m; the limit is " + FormatNumber(cMaxInitialOverlapRatio) +
           " x (set simulation.allow_initial_overlap = true to start so on purpose)");
}

/// The [model] choices the float contact law does not have, and the pair that does not go
/// together, named by their keys (the kernel's own check names its SceneDesc fields).
void CheckModelChoices(const SceneFile& file) {
  const dem::SceneDesc& s = file.scene;
  if (s.rollingModel == dem::ERollingModel::RelativeSpin && s.rollingLever == dem::ERollingLever::Body)
    Fail("model.rolling_lever", "\"body\" belongs to model.rolling = \"edem_cdt\" (\"liggghts_cdt\" takes R*)");
  if (s.precision != dem::EPrecision::Float) return;
  const auto need = [](const char* key, bool asked, const char* value) {
    if (asked) Fail(key, std::string(value) + " needs simulation.precision = \"double\" (the float law has the defaults only)");
  };
  need("model.rolling_lever", s.rollingLever == dem::ERollingLever::Body, "\"body\"");
  need("model.rolling", s.rollingModel == dem::ERollingModel::RelativeSpin, "\"liggghts_cdt\"");
  need("model.rolling_normal_force", s.rollingNormalForce != dem::ENormalForce::Elastic, "\"total\"");
  need("model.coulomb_normal_force", s.coulombNormalForce != dem::ENormalForce::Total, "\"elastic\"");
  need("model.damping_step", s.dampingStep != dem::EDampingStep::HalfStep, "\"end_of_step\"");
}

}  // namespace

void CheckScenePhysics(const SceneFile& file) {
  CheckModelChoices(file);
  CheckExplicitStep(file);
  CheckInitialOverlaps(file);
}

}  // namespace repose::detail
