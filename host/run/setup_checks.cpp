// The setup checks that need the built scene (docs/stability.md).
//
// The step against the contact: velocity Verlet evaluates the contact damping at the half-step
// velocity, and a damped Hertz impact is stable only when the step is a fair fraction of the
// contact time. A scan of one damped impact at every phase of the first step (docs/stability.md)
// found, at e = 0.1 (the paper's), a restitution up to 1.6 (energy made) at 3 steps per contact,
// up to 1.0 at 3.5, and the right 0.03-0.09 from 4 steps on; the elastic contact is within 3% at
// 4 steps. So 4 is the floor: the least steps per contact at which the contact law still takes
// energy out instead of putting it in. The impact speed is a bound (a fall through the whole
// scene height), so the paper's scene sits at 9.5 steps by it, and 12-20 at the speeds its grains
// really reach.

#include "run/setup_checks.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "common/text_format.h"
#include "dem/world.h"
#include "repose/grain_mix.h"
#include "repose/repose_protocol.h"

namespace repose {

namespace {

double Dot(const dem::Vec3& a, const dem::Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double Length(const dem::Vec3& v) { return std::sqrt(Dot(v, v)); }

/// Bounding radius of a body about its reference point, and its smallest sphere.
struct BodyExtent {
  double bound = 0.0;
  double smallest = 0.0;
  double largest = 0.0;
};

BodyExtent Extent(const dem::BodyDesc& b) {
  if (b.spheres.empty()) return {b.radius, b.radius, b.radius};
  BodyExtent e{0.0, INFINITY, 0.0};
  for (const dem::ClumpSphere& s : b.spheres) {
    e.bound = std::max(e.bound, Length(s.offset) + s.radius);
    e.smallest = std::min(e.smallest, s.radius);
    e.largest = std::max(e.largest, s.radius);
  }
  return e;
}

/// E* of two materials (docs/design.md section 1).
double EffectiveYoung(const dem::MaterialDesc& a, const dem::MaterialDesc& b) {
  const double ea = 2.0 * a.shearModulus * (1.0 + a.poisson), eb = 2.0 * b.shearModulus * (1.0 + b.poisson);
  return 1.0 / ((1.0 - a.poisson * a.poisson) / ea + (1.0 - b.poisson * b.poisson) / eb);
}

/// Deepest overlap of a Hertz impact at approach speed v (Johnson 1985, eq. 11.23).
double HertzMaxOverlap(double mass, double radius, double young, double speed) {
  return std::pow(15.0 * mass * speed * speed / (16.0 * young * std::sqrt(radius)), 0.4);
}

std::string Bytes(double bytes) { return FormatG(bytes, 3) + " bytes (" + FormatG(bytes / (1024.0 * 1024.0 * 1024.0), 3) + " GiB)"; }

/// One kind of contact the scene can have at SceneSpeeds::impact, with the bodies that make it
/// shortest (for the step) and deepest for its size (for the overlap).
struct ContactKind {
  std::string name;          ///< "grain-concrete (body-wall)"
  std::string softer;        ///< the material with the smaller shear modulus
  double young = 0.0;        ///< E* (unit: Pa)
  double lightMass = 0.0;    ///< m* of the lightest bodies (unit: kg)
  double radius = 0.0;       ///< R* of the smallest spheres (unit: m)
  /// Bound on m*^(2/5) R*^(-1/5) / r over the contacts of this kind, r the smaller sphere of the
  /// contact: delta_max / r is (15 v^2 / (16 E*))^(2/5) times it.
  double depthFactor = 0.0;
};

/// Every pair of materials whose bodies can touch (body-body and body-wall), from the bodies'
/// extremes per material: bounds, conservative for mixtures of sizes.
std::vector<ContactKind> ContactKinds(const dem::SceneDesc& scene) {
  struct MaterialBodies {
    int count = 0;
    double light = INFINITY;  ///< lightest body (unit: kg)
    double radius = INFINITY; ///< smallest sphere (unit: m)
    double bodyDepth = 0.0;   ///< largest depthFactor of its bodies' spheres against any body
    double wallDepth = 0.0;   ///< largest depthFactor of its bodies' spheres against a wall
  };
  // A clump's mass lies between its largest sphere's (the union holds it) and the sum of its
  // spheres'. For the depth, the body that owns the contact's smaller sphere (radius r, mass M)
  // bounds it whatever the other one is: m* <= M and R* >= r / 2 (against a wall R* = r).
  std::vector<MaterialBodies> byMaterial(scene.materials.size());
  for (const dem::BodyDesc& b : scene.bodies) {
    const BodyExtent e = Extent(b);
    const dem::MaterialDesc& m = scene.materials[static_cast<std::size_t>(b.material)];
    const double ball = m.density * 4.0 / 3.0 * std::numbers::pi;
    double sum = 0.0;
    if (b.spheres.empty()) sum = ball * b.radius * b.radius * b.radius;
    for (const dem::ClumpSphere& s : b.spheres) sum += ball * s.radius * s.radius * s.radius;
    MaterialBodies& k = byMaterial[static_cast<std::size_t>(b.material)];
    ++k.count;
    k.light = std::min(k.light, ball * e.largest * e.largest * e.largest);
    k.radius = std::min(k.radius, e.smallest);
    const double r = e.smallest;
    k.bodyDepth = std::max(k.bodyDepth, std::pow(sum, 0.4) * std::pow(0.5 * r, -0.2) / r);
    k.wallDepth = std::max(k.wallDepth, std::pow(sum, 0.4) * std::pow(r, -0.2) / r);
  }
  std::vector<ContactKind> kinds;
  const auto add = [&](std::size_t a, std::size_t b, double light, double radius, double depth, const char* what) {
    const dem::MaterialDesc &ma = scene.materials[a], &mb = scene.materials[b];
    kinds.push_back({ma.name + "-" + mb.name + " (" + what + ")", ma.shearModulus <= mb.shearModulus ? ma.name : mb.name,
                     EffectiveYoung(ma, mb), light, radius, depth});
  };
  for (std::size_t a = 0; a < byMaterial.size(); ++a) {
    const MaterialBodies& ka = byMaterial[a];
    if (ka.count == 0) continue;
    for (std::size_t b = a; b < byMaterial.size(); ++b) {
      const MaterialBodies& kb = byMaterial[b];
      if (kb.count < (b == a ? 2 : 1)) continue;  // a lone body of a material never meets its own kind
      add(a, b, ka.light * kb.light / (ka.light + kb.light), ka.radius * kb.radius / (ka.radius + kb.radius),
          std::max(ka.bodyDepth, kb.bodyDepth), "body-body");
    }
    for (const dem::WallDesc& w : scene.walls) {
      add(a, static_cast<std::size_t>(w.material), ka.light, ka.radius, ka.wallDepth, "body-wall");
    }
  }
  return kinds;
}

std::string ImpactText(const SceneSpeeds& speeds) {
  return FormatG(speeds.impact, 3) + " m/s: start speed " + FormatG(speeds.body, 3) + " m/s, a fall of " +
         FormatG(speeds.height, 3) + " m, walls at " + FormatG(speeds.wall, 3) + " m/s";
}

}  // namespace

SceneSpeeds EstimateSpeeds(const dem::SceneDesc& scene) {
  SceneSpeeds s;
  const double g = Length(scene.gravity);
  const dem::Vec3 up = g > 0.0 ? dem::Vec3{-scene.gravity.x / g, -scene.gravity.y / g, -scene.gravity.z / g} : dem::Vec3{0, 1, 0};
  double top = -INFINITY, bottom = INFINITY;
  for (const dem::BodyDesc& b : scene.bodies) {
    const BodyExtent e = Extent(b);
    s.body = std::max(s.body, Length(b.velocity) + Length(b.angularVelocity) * e.bound);
    const double h = Dot(b.position, up);
    top = std::max(top, h + e.bound);
    bottom = std::min(bottom, h - e.bound);
  }
  for (const dem::WallDesc& w : scene.walls) {
    if (w.moving) s.wall = std::max(s.wall, Length(w.motion.velocity));
    // A floor (a plane facing up) and a tube's lower end are where a fall can end.
    if (w.type == dem::EWallType::Plane && Dot(w.normal, up) > 0.0) bottom = std::min(bottom, Dot(w.point, up));
    if (w.type == dem::EWallType::Cylinder)
      bottom = std::min({bottom, Dot(w.base, up), Dot(w.base, up) + w.height * Dot(w.axis, up)});
  }
  s.height = top > bottom ? top - bottom : 0.0;
  s.fall = std::sqrt(s.body * s.body + 2.0 * g * s.height);
  s.impact = s.fall + std::max(s.body, s.wall);
  return s;
}

void CheckContactResolution(const dem::SceneDesc& scene) {
  const SceneSpeeds speeds = EstimateSpeeds(scene);
  if (!(speeds.impact > 0.0)) return;  // nothing can ever hit anything
  const double dt = dem::SceneTimeStep(scene);
  double shortest = INFINITY;
  std::string pair;
  for (const ContactKind& k : ContactKinds(scene)) {
    const double time = 2.9432 * HertzMaxOverlap(k.lightMass, k.radius, k.young, speeds.impact) / speeds.impact;
    if (time < shortest) shortest = time, pair = k.name;
  }
  const double steps = shortest / dt;
  if (steps >= cMinStepsPerContact) return;
  const std::string key = scene.dt > 0.0 ? "simulation.dt" : "simulation.dt_rayleigh_fraction";
  const std::string value = scene.dt > 0.0 ? FormatG(scene.dt, 4) + " s" : FormatG(scene.dtRayleighFraction, 4) + " (dt " + FormatG(dt, 4) + " s)";
  throw InputError(key + ": " + value + " resolves the Hertz contact " + pair + " at the fastest impact the scene can reach (" +
                   ImpactText(speeds) + "; contact time " + FormatG(shortest, 3) + " s) in " + FormatG(steps, 3) +
                   " steps; it needs at least " + FormatG(cMinStepsPerContact, 3) + " (dt <= " +
                   FormatG(shortest / cMinStepsPerContact, 3) + " s)");
}

void CheckContactDepth(const dem::SceneDesc& scene) {
  const SceneSpeeds speeds = EstimateSpeeds(scene);
  if (!(speeds.impact > 0.0)) return;
  const std::vector<ContactKind> kinds = ContactKinds(scene);
  double depth = 0.0;
  const ContactKind* deepest = nullptr;
  for (const ContactKind& k : kinds) {
    const double d = std::pow(15.0 * speeds.impact * speeds.impact / (16.0 * k.young), 0.4) * k.depthFactor;
    if (d > depth) depth = d, deepest = &k;
  }
  if (depth > cMaxOverlapRatio) {
    const ContactKind& k = *deepest;
    // delta_max goes as E*^(-2/5): the E* that brings it down to the limit.
    const double young = k.young * std::pow(depth / cMaxOverlapRatio, 2.5);
    throw InputError("materials." + k.softer + ".shear_modulus: the Hertz contact " + k.name +
                     " at the fastest impact the scene can reach (" + ImpactText(speeds) + ") overlaps by " +
                     FormatG(depth, 3) + " x the smaller radius; Hertz's law holds to " + FormatG(cMaxOverlapRatio, 3) +
                     " x, and past it the bodies go through each other (E* " + FormatG(k.young, 3) +
                     " Pa; it needs E* >= " + FormatG(young, 3) + " Pa, or slower bodies)");
  }
}

void CheckContacts(const dem::SceneDesc& scene) {
  CheckContactResolution(scene);
  CheckContactDepth(scene);
}

std::optional<std::uint64_t> AvailableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream fields(line.substr(13));
    std::uint64_t kib = 0;
    if (fields >> kib) return kib * 1024;
  }
  const long pages = sysconf(_SC_AVPHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0) return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
  return std::nullopt;
}

void CheckMemory(const dem::SceneDesc& scene, const dem::Capacity& capacity, std::uint64_t hostBytes,
                 const std::string& key) {
  const std::optional<std::uint64_t> available = AvailableMemoryBytes();
  if (!available) return;  // nothing to compare with; the allocation itself will tell
  const double world = static_cast<double>(dem::World::RequiredBytes(scene, capacity));
  const double needed = world + static_cast<double>(hostBytes);
  if (needed <= static_cast<double>(*available)) return;
  throw InputError(key + ": the scene needs about " + Bytes(needed) + " (the world's block for capacity max_spheres = " +
                   std::to_string(capacity.maxSpheres) + ", max_pairs = " + std::to_string(capacity.maxPairs) + ": " +
                   Bytes(world) + "; the scene description: " + Bytes(static_cast<double>(hostBytes)) +
                   "), more than the " + Bytes(static_cast<double>(*available)) + " available (MemAvailable)");
}

void CheckReposeMemory(const SceneFile& file) {
  const ReposeSettings& s = *file.repose;
  const GrainMix mix = ReposeGrainMix(file);
  std::int64_t spheres = 0;
  for (std::size_t k = 0; k < mix.shapes.size(); ++k) spheres += mix.counts[k] * static_cast<std::int64_t>(mix.shapes[k].spheres.size());
  const std::int64_t grains = mix.Total();
  // A stand-in with one grain of each shape and the repose walls (floor and tube first) lays out the
  // same arrays as the real scene; the capacity carries the counts.
  dem::SceneDesc layout = file.scene;
  layout.walls.resize(layout.walls.size() + 2);
  for (const GrainShape& shape : mix.shapes) {
    dem::BodyDesc grain;
    grain.material = s.grainMaterial;
    grain.radius = shape.spheres[0].radius;
    if (shape.spheres.size() > 1) grain.spheres = shape.spheres;
    layout.bodies.push_back(grain);
  }
  const dem::Capacity capacity = dem::CapacityForCounts(spheres, grains, static_cast<std::int64_t>(layout.walls.size()));
  // The fill keeps each grain's description and each sphere's placement (centre, radius, grid link).
  constexpr std::uint64_t cFillBytesPerSphere = 48;
  const std::uint64_t host = static_cast<std::uint64_t>(grains) * sizeof(dem::BodyDesc) +
                             static_cast<std::uint64_t>(spheres) * (sizeof(dem::ClumpSphere) + cFillBytesPerSphere);
  CheckMemory(layout, capacity, host, s.count > 0 ? "repose.count" : "repose.total_mass");
}

}  // namespace repose
