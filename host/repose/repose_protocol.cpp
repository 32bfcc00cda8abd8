// The paper's repose test (docs/design.md section 4): the scene it builds and the pile it measures.
//
// Scene: the file's materials and interactions, the floor y = 0, the open tube standing on it,
// still until settle_time and then lifting at lift_speed, and the fill of grains inside it.
// `scale` shrinks the tube and the fill together (mass x scale^3) for quick runs.

#include "repose/repose_protocol.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "repose/grain_mix.h"
#include "repose/repose_angle.h"
#include "repose/front_spread.h"
#include "repose/repose_fill.h"
#include "repose/repose_measures.h"

namespace repose {

namespace {

/// Kept free between inserted grains and from the tube, so that nothing starts in contact.
constexpr double cFillClearance = 1.0e-5;

/// Every sphere of the world's state, as the pile and fill readings take them.
std::vector<PileSphere> SpheresOf(const dem::World& world) {
  std::vector<PileSphere> spheres;
  spheres.reserve(static_cast<std::size_t>(world.SphereCount()));
  for (std::int64_t k = 0; k < world.SphereCount(); ++k) {
    const dem::SphereState s = world.Sphere(k);
    spheres.push_back({s.position.x, s.position.y, s.position.z, s.radius, s.body});
  }
  return spheres;
}

}  // namespace

std::int64_t ReposeGrainCount(const SceneFile& file) { return ReposeGrainMix(file).Total(); }

dem::SceneDesc BuildReposeScene(const SceneFile& file) {
  const ReposeSettings& s = *file.repose;
  dem::SceneDesc scene = file.scene;
  const double radius = 0.5 * s.cylinderDiameter * s.scale;
  const double height = s.cylinderHeight * s.scale;

  dem::WallDesc floor;
  floor.type = dem::EWallType::Plane;
  floor.material = s.floorMaterial;
  floor.point = {0.0, 0.0, 0.0};
  floor.normal = {0.0, 1.0, 0.0};
  dem::WallDesc tube;
  tube.type = dem::EWallType::Cylinder;
  tube.material = s.cylinderMaterial;
  tube.base = {0.0, 0.0, 0.0};
  tube.axis = {0.0, 1.0, 0.0};
  tube.radius = radius;
  tube.height = height;
  tube.moving = true;
  tube.motion.start = s.settleTime;
  tube.motion.velocity = {0.0, s.liftSpeed, 0.0};
  scene.walls.insert(scene.walls.begin(), {floor, tube});

  const GrainMix mix = ReposeGrainMix(file);
  scene.bodies = FillCylinder(mix.shapes, PlacementOrder(mix, file.run.seed), FillRegion{radius, height, cFillClearance},
                              s.grainMaterial, file.run.seed);
  return scene;
}

FillMeasure MeasureFillInTube(const dem::World& world, const ReposeSettings& settings) {
  std::vector<PileSphere> spheres = SpheresOf(world);
  std::vector<GrainMass> grains;
  grains.reserve(static_cast<std::size_t>(world.BodyCount()));
  for (std::int64_t g = 0; g < world.BodyCount(); ++g) {
    const dem::BodyState b = world.Body(g);
    grains.push_back({b.position.x, b.position.y, b.position.z, b.mass});
  }
  const FillReading f = MeasureFill(spheres, grains, 0.5 * settings.cylinderDiameter * settings.scale,
                                    settings.cylinderHeight * settings.scale);
  FillMeasure out;
  out.massKg = f.massKg;
  if (f.cells > 0) {
    out.heightM = f.heightM;
    out.bulkDensity = f.bulkDensity;
  }
  return out;
}

double MeasureFrontRadius(const dem::World& world) { return FrontRadius(SpheresOf(world)); }

PileMeasure MeasurePile(const dem::World& world, const ReposeSettings& settings, MeasuredPile* outPile) {
  std::vector<PileSphere> spheres = SpheresOf(world);
  std::vector<GrainCentre> centres;
  centres.reserve(static_cast<std::size_t>(world.BodyCount()));
  for (std::int64_t g = 0; g < world.BodyCount(); ++g) {
    const dem::Vec3 c = world.Body(g).position;
    centres.push_back({c.x, c.y, c.z});
  }
  std::vector<std::uint8_t> inPile;
  const PileAngles a = MeasurePileAngles(spheres, world.BodyCount(), settings.pileGapRatio, &centres, &inPile);
  PileMeasure out;
  out.alphaXDeg = a.alphaXDeg;
  out.alphaZDeg = a.alphaZDeg;
  out.alphaDeg = a.alphaDeg;
  out.pileHeight = a.yMax;
  out.xMax = a.xMax;
  out.zMax = a.zMax;
  out.excludedGrains = a.excludedGrains;
  out.pileGrains = a.pileGrains;
  out.x0 = a.x0;
  out.z0 = a.z0;
  out.footprintRadius = a.footprintRadius;
  if (a.fitRings >= 3) out.alphaFitDeg = a.alphaFitDeg;
  out.alphaTopDeg = a.alphaTopDeg;
  out.alphaComDeg = a.alphaComDeg;
  const PileReading extent = MeasurePileExtent(spheres, inPile);
  out.pileTopHeight = extent.topHeightM;
  out.footprintDiameter = extent.footprintDiameterM;
  out.strayShare = static_cast<double>(a.excludedGrains) / static_cast<double>(world.BodyCount());
  // A gap of 1e9 radii links every grain: no exclusion at all.
  for (const double gap : {0.02, 0.05, 0.2, 0.5, 1.0e9}) {
    const PileAngles v = MeasurePileAngles(spheres, world.BodyCount(), gap);
    out.byGap.push_back({gap, v.alphaDeg, v.excludedGrains});
  }
  if (outPile != nullptr) *outPile = {std::move(spheres), std::move(inPile), a};
  return out;
}

}  // namespace repose
