// fuzz_scene: any bytes as scene text through repose::ParseSceneText (no overrides).
//
// Each input must either throw repose::InputError (or dem::SceneError) with a non-empty one-line
// message, or return a sane SceneFile: every material index in range, every number finite,
// radii, moduli, densities and durations positive, e in (0, 1], friction >= 0, nu in [0, 0.5),
// unit normals, axes and orientations. A returned scene's effectiveToml must parse again to the
// same scene (it is written to DIR/scene.toml to reproduce the run). Any other exception, an
// abort, or a sanitizer report is a bug.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include <toml++/toml.h>

#include "dem/world.h"
#include "fuzz_support.h"
#include "common/input_error.h"
#include "scene/scene_file.h"

namespace {

constexpr const char* cTarget = "fuzz_scene";
/// DEM_FUZZ_VERBOSE=1 prints each input's outcome (for triage: `fuzz_scene FILE...`).
const bool cVerbose = std::getenv("DEM_FUZZ_VERBOSE") != nullptr;

/// A message must be one non-empty line (file text in it is escaped: fuzz/crashes/README.md).
void CheckMessage(const char* kind, const char* message) {
  const bool empty = std::strlen(message) == 0;
  const bool oneLine = std::strpbrk(message, "\n\r") == nullptr;
  if ((!empty && oneLine)) return;
  FUZZ_CHECK(cTarget, !empty, "%s with an empty message", kind);
  FUZZ_CHECK(cTarget, oneLine, "%s message is not one line: \"%s\"", kind, message);
}

bool Finite(const dem::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double Length(const dem::Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
bool Unit(const dem::Vec3& v) { return Finite(v) && std::fabs(Length(v) - 1.0) <= 1e-12; }
bool Unit(const dem::Quat& q) {
  const double length = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return std::isfinite(length) && std::fabs(length - 1.0) <= 1e-12;
}
bool Positive(double x) { return std::isfinite(x) && x > 0.0; }
bool NonNegative(double x) { return std::isfinite(x) && x >= 0.0; }

void CheckSane(const repose::SceneFile& file) {
  const dem::SceneDesc& s = file.scene;
  const int materials = static_cast<int>(s.materials.size());
  auto inRange = [&](int m) { return m >= 0 && m < materials; };
  for (std::size_t m = 0; m < s.materials.size(); ++m) {
    const dem::MaterialDesc& d = s.materials[m];
    FUZZ_CHECK(cTarget, Positive(d.shearModulus) && Positive(d.density) && d.poisson >= 0.0 && d.poisson < 0.5,
               "materials[%zu] (%s): G %g, nu %g, rho %g", m, d.name.c_str(), d.shearModulus, d.poisson, d.density);
  }
  for (std::size_t i = 0; i < s.interactions.size(); ++i) {
    const dem::InteractionDesc& it = s.interactions[i];
    FUZZ_CHECK(cTarget, inRange(it.materialA) && inRange(it.materialB), "interactions[%zu]: materials %d, %d of %d", i,
               it.materialA, it.materialB, materials);
    FUZZ_CHECK(cTarget, it.restitution > 0.0 && it.restitution <= 1.0 && NonNegative(it.staticFriction) &&
                            NonNegative(it.rollingFriction),
               "interactions[%zu]: e %g, mu_s %g, mu_r %g", i, it.restitution, it.staticFriction, it.rollingFriction);
  }
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    const dem::BodyDesc& body = s.bodies[b];
    FUZZ_CHECK(cTarget, inRange(body.material), "bodies[%zu]: material %d of %d", b, body.material, materials);
    if (body.spheres.empty()) {
      FUZZ_CHECK(cTarget, Positive(body.radius), "bodies[%zu]: radius %g", b, body.radius);
    }
    for (std::size_t k = 0; k < body.spheres.size(); ++k) {
      FUZZ_CHECK(cTarget, Positive(body.spheres[k].radius) && Finite(body.spheres[k].offset),
                 "bodies[%zu].spheres[%zu]: radius %g", b, k, body.spheres[k].radius);
    }
    FUZZ_CHECK(cTarget, Finite(body.position) && Finite(body.velocity) && Finite(body.angularVelocity),
               "bodies[%zu]: state not finite", b);
    FUZZ_CHECK(cTarget, Unit(body.orientation), "bodies[%zu]: orientation [%g, %g, %g, %g] is not a unit quaternion", b,
               body.orientation.w, body.orientation.x, body.orientation.y, body.orientation.z);
  }
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const dem::WallDesc& wall = s.walls[w];
    FUZZ_CHECK(cTarget, inRange(wall.material), "walls[%zu]: material %d of %d", w, wall.material, materials);
    FUZZ_CHECK(cTarget, Finite(wall.point) && Finite(wall.base) && Finite(wall.motion.velocity) &&
                            NonNegative(wall.motion.start),
               "walls[%zu]: point, base or motion not finite", w);
    if (wall.type == dem::EWallType::Plane) {
      FUZZ_CHECK(cTarget, Unit(wall.normal), "walls[%zu]: plane normal [%g, %g, %g] is not a unit vector", w,
                 wall.normal.x, wall.normal.y, wall.normal.z);
    } else {
      FUZZ_CHECK(cTarget, Unit(wall.axis) && Positive(wall.radius) && Positive(wall.height),
                 "walls[%zu]: cylinder axis [%g, %g, %g], radius %g, height %g", w, wall.axis.x, wall.axis.y,
                 wall.axis.z, wall.radius, wall.height);
    }
  }
  FUZZ_CHECK(cTarget, Finite(s.gravity) && NonNegative(s.dt) && s.dtRayleighFraction > 0.0 &&
                          s.dtRayleighFraction <= 1.0 && NonNegative(s.skin) && s.threads >= 1,
             "simulation: dt %g, fraction %g, skin %g, threads %d", s.dt, s.dtRayleighFraction, s.skin, s.threads);
  FUZZ_CHECK(cTarget, Positive(file.run.duration), "simulation.duration %g", file.run.duration);
  FUZZ_CHECK(cTarget, file.repose || !s.bodies.empty(), "a scene with nothing to run was accepted");
  if (file.output.traceInterval) {
    FUZZ_CHECK(cTarget, Positive(*file.output.traceInterval), "output.trace_interval %g", *file.output.traceInterval);
  }
  if (file.repose) {
    const repose::ReposeSettings& r = *file.repose;
    FUZZ_CHECK(cTarget, inRange(r.grainMaterial) && inRange(r.cylinderMaterial) && inRange(r.floorMaterial),
               "repose materials %d, %d, %d of %d", r.grainMaterial, r.cylinderMaterial, r.floorMaterial, materials);
    FUZZ_CHECK(cTarget, Positive(r.sphereRadius) && r.d >= 0.0 && r.d <= 2.0 * r.sphereRadius &&
                            Positive(r.cylinderDiameter) && Positive(r.cylinderHeight) && Positive(r.liftSpeed) &&
                            Positive(r.scale) && NonNegative(r.settleTime) && NonNegative(r.pileGapRatio) &&
                            r.settleTime < file.run.duration && (r.count >= 1 || Positive(r.totalMass)),
               "repose: R %g, d %g, D %g, H %g, lift %g, scale %g, settle %g, count %lld, mass %g", r.sphereRadius, r.d,
               r.cylinderDiameter, r.cylinderHeight, r.liftSpeed, r.scale, r.settleTime,
               static_cast<long long>(r.count), r.totalMass);
    FUZZ_CHECK(cTarget, r.cylinderDiameter * r.scale > 2.0 * r.sphereRadius + r.d, "repose: tube narrower than a grain");
  }
}

bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool Same(const dem::Vec3& a, const dem::Vec3& b) { return Same(a.x, b.x) && Same(a.y, b.y) && Same(a.z, b.z); }
bool Same(const dem::Quat& a, const dem::Quat& b) {
  return Same(a.w, b.w) && Same(a.x, b.x) && Same(a.y, b.y) && Same(a.z, b.z);
}

/// The first field where two parsed scenes differ, or nullptr.
const char* Difference(const repose::SceneFile& a, const repose::SceneFile& b) {
  const dem::SceneDesc &s = a.scene, &t = b.scene;
  if (s.materials.size() != t.materials.size()) return "materials count";
  for (std::size_t m = 0; m < s.materials.size(); ++m) {
    const dem::MaterialDesc &x = s.materials[m], &y = t.materials[m];
    if (x.name != y.name) return "material name";
    if (!Same(x.shearModulus, y.shearModulus) || !Same(x.poisson, y.poisson) || !Same(x.density, y.density)) {
      return "material values";
    }
  }
  if (s.interactions.size() != t.interactions.size()) return "interactions count";
  for (std::size_t i = 0; i < s.interactions.size(); ++i) {
    const dem::InteractionDesc &x = s.interactions[i], &y = t.interactions[i];
    if (x.materialA != y.materialA || x.materialB != y.materialB || !Same(x.restitution, y.restitution) ||
        !Same(x.staticFriction, y.staticFriction) || !Same(x.rollingFriction, y.rollingFriction)) {
      return "interaction";
    }
  }
  if (s.bodies.size() != t.bodies.size()) return "bodies count";
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    const dem::BodyDesc &x = s.bodies[k], &y = t.bodies[k];
    if (x.material != y.material || !Same(x.radius, y.radius) || x.spheres.size() != y.spheres.size() ||
        !Same(x.position, y.position) || !Same(x.velocity, y.velocity) || !Same(x.angularVelocity, y.angularVelocity) ||
        !Same(x.orientation, y.orientation)) {
      return "body";
    }
    for (std::size_t c = 0; c < x.spheres.size(); ++c) {
      if (!Same(x.spheres[c].offset, y.spheres[c].offset) || !Same(x.spheres[c].radius, y.spheres[c].radius)) {
        return "clump sphere";
      }
    }
  }
  if (s.walls.size() != t.walls.size()) return "walls count";
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const dem::WallDesc &x = s.walls[w], &y = t.walls[w];
    if (x.type != y.type || x.material != y.material || !Same(x.point, y.point) || !Same(x.normal, y.normal) ||
        !Same(x.base, y.base) || !Same(x.axis, y.axis) || !Same(x.radius, y.radius) || !Same(x.height, y.height) ||
        x.moving != y.moving || !Same(x.motion.start, y.motion.start) || !Same(x.motion.velocity, y.motion.velocity)) {
      return "wall";
    }
  }
  if (!Same(s.gravity, t.gravity) || !Same(s.dt, t.dt) || !Same(s.dtRayleighFraction, t.dtRayleighFraction) ||
      !Same(s.skin, t.skin) || s.threads != t.threads || s.resortEvery != t.resortEvery ||
      s.recordContacts != t.recordContacts) {
    return "simulation";
  }
  if (!Same(a.run.duration, b.run.duration) || a.run.seed != b.run.seed || a.run.threads != b.run.threads) return "run";
  if (a.output.traceInterval.has_value() != b.output.traceInterval.has_value() ||
      (a.output.traceInterval && !Same(*a.output.traceInterval, *b.output.traceInterval))) {
    return "output";
  }
  if (a.repose.has_value() != b.repose.has_value()) return "repose presence";
  if (a.repose) {
    const repose::ReposeSettings &x = *a.repose, &y = *b.repose;
    if (!Same(x.d, y.d) || !Same(x.sphereRadius, y.sphereRadius) || !Same(x.cylinderDiameter, y.cylinderDiameter) ||
        !Same(x.cylinderHeight, y.cylinderHeight) || !Same(x.totalMass, y.totalMass) || x.count != y.count ||
        !Same(x.settleTime, y.settleTime) || !Same(x.liftSpeed, y.liftSpeed) || !Same(x.pileGapRatio, y.pileGapRatio) ||
        !Same(x.scale, y.scale) || x.grainMaterial != y.grainMaterial || x.cylinderMaterial != y.cylinderMaterial ||
        x.floorMaterial != y.floorMaterial) {
      return "repose";
    }
  }
  return nullptr;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  repose::SceneFile file;
  try {
    file = repose::ParseSceneText(text, "fuzz.toml", {});
  } catch (const repose::InputError& error) {
    if (cVerbose) std::fprintf(stderr, "fuzz_scene: InputError: %s\n", error.what());
    CheckMessage("InputError", error.what());
    return 0;
  } catch (const dem::SceneError& error) {
    if (cVerbose) std::fprintf(stderr, "fuzz_scene: SceneError: %s\n", error.what());
    CheckMessage("SceneError", error.what());
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fuzz_scene: unexpected exception %s: %s\n", typeid(error).name(), error.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz_scene: unexpected exception of unknown type\n");
    std::abort();
  }
  if (cVerbose) {
    std::fprintf(stderr, "fuzz_scene: accepted: %zu materials, %zu bodies, %zu walls%s\n", file.scene.materials.size(),
                 file.scene.bodies.size(), file.scene.walls.size(), file.repose ? ", repose" : "");
  }
  CheckSane(file);

  // The effective scene reproduces the run: it must parse to the same scene.
  repose::SceneFile again;
  try {
    again = repose::ParseSceneText(file.effectiveToml, "effective.toml", {});
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fuzz_scene: effectiveToml does not parse: %s\n--- effectiveToml ---\n%s\n", error.what(),
                 file.effectiveToml.c_str());
    std::abort();
  }
  const char* difference = Difference(file, again);
  FUZZ_CHECK(cTarget, difference == nullptr, "effectiveToml parses to a different scene (%s):\n%s", difference,
             file.effectiveToml.c_str());
  return 0;
}
