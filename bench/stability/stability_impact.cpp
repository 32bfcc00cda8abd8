#include "stability_impact.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>

#include "common/input_error.h"
#include "dem/capacity.h"
#include "dem/world.h"
#include "run/owned_world.h"
#include "run/setup_checks.h"
#include "run/watchdog.h"

namespace stability {

namespace {

// The paper's grain (Table 1) but for G, which the map sweeps: R = 4 mm as in the unstable cases of docs/stability.md.
constexpr double cRadius = 0.004;   // the smaller sphere (unit: m)
constexpr double cPoisson = 0.31;
constexpr double cDensity = 1180.0;  // (unit: kg/m^3)
constexpr std::int64_t cMaxSteps = 200000;

double SphereMass(double r) { return cDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

/// Johnson's elastic Hertz contact time t_c = 2.9432 (15 m* / (16 E* sqrt(R*)))^(2/5) v^(-1/5). (unit: s)
double HertzContactTime(double mass, double radius, double effectiveYoung, double speed) {
  const double k = 16.0 / 15.0 * effectiveYoung * std::sqrt(radius);
  return 2.9432 * std::pow(mass / k, 0.4) * std::pow(speed, -0.2);
}

dem::BodyDesc SphereBody(double radius, dem::Vec3 position, dem::Vec3 velocity) {
  dem::BodyDesc b;
  b.material = 0;
  b.radius = radius;
  b.position = position;
  b.velocity = velocity;
  return b;
}

/// The cell's scene with the bodies `gap` apart (unit: m). No gravity and no friction, so the
/// impact speed is the one asked and the rebound is purely normal.
dem::SceneDesc BuildScene(const CellInput& in, double gap) {
  dem::SceneDesc s;
  s.materials = {{"grain", in.shearModulus, cPoisson, cDensity}};
  dem::InteractionDesc law;
  law.materialA = 0;
  law.materialB = 0;
  law.restitution = in.restitution;
  s.interactions = {law};
  s.gravity = {0.0, 0.0, 0.0};
  s.precision = in.precision;
  if (in.kind == EImpactKind::SphereSphere) {
    const double r1 = cRadius * in.radiusRatio;
    const double m0 = SphereMass(cRadius), m1 = SphereMass(r1);
    const double half = 0.5 * (cRadius + r1 + gap);
    // Zero total momentum: all kinetic energy is relative motion, so KE_end / KE_start = e^2.
    s.bodies = {SphereBody(cRadius, {-half, 0.0, 0.0}, {in.speed * m1 / (m0 + m1), 0.0, 0.0}),
                SphereBody(r1, {half, 0.0, 0.0}, {-in.speed * m0 / (m0 + m1), 0.0, 0.0})};
  } else {
    dem::BodyDesc b = SphereBody(cRadius, {0.0, cRadius + gap, 0.0}, {0.0, -in.speed, 0.0});
    if (in.kind == EImpactKind::ClumpWall) {
      // The axis lies level so both spheres touch at once: a normal impact whose rebound is e.
      b.radius = 0.0;
      b.spheres = {{{-0.5 * cRadius, 0.0, 0.0}, cRadius}, {{0.5 * cRadius, 0.0, 0.0}, cRadius}};
    }
    s.bodies = {b};
    dem::WallDesc floor;
    floor.type = dem::EWallType::Plane;
    floor.material = 0;
    floor.normal = {0.0, 1.0, 0.0};
    s.walls = {floor};
  }
  return s;
}

/// Overlap of the impact from the positions (unit: m); a centre past what it touches counts.
double Overlap(const CellInput& in, const dem::World& w) {
  if (in.kind == EImpactKind::SphereSphere) {
    const dem::Vec3 a = w.Body(0).position, b = w.Body(1).position;
    const double d = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
    // Signed along x: spheres that passed through each other have b.x < a.x.
    return cRadius * (1.0 + in.radiusRatio) - (b.x >= a.x ? d : -d);
  }
  double deepest = -std::numeric_limits<double>::infinity();
  for (std::int64_t i = 0; i < w.SphereCount(); ++i) {
    const dem::SphereState s = w.Sphere(i);
    deepest = std::max(deepest, s.radius - s.position.y);
  }
  return deepest;
}

/// Rebound normal speed (positive when the bodies move apart) (unit: m/s).
double SeparationSpeed(const CellInput& in, const dem::World& w) {
  if (in.kind == EImpactKind::SphereSphere) return w.Body(1).velocity.x - w.Body(0).velocity.x;
  return w.Body(0).velocity.y;
}

double EffectiveYoung(double shearModulus) {
  const double young = 2.0 * shearModulus * (1.0 + cPoisson);
  return young / (2.0 * (1.0 - cPoisson * cPoisson));  // two bodies of the one material
}

}  // namespace

const char* KindName(EImpactKind kind) {
  switch (kind) {
    case EImpactKind::SphereSphere: return "sphere-sphere";
    case EImpactKind::SphereWall: return "sphere-wall";
    case EImpactKind::ClumpWall: return "clump-wall";
  }
  return "?";
}

CellResult RunCell(const CellInput& in) {
  CellResult out;
  // T_R and the step first (T_R depends on the radii only), then the gap that puts the first
  // touch touchPhase into the third step (the Verlet scan shows the outcome depends on it).
  dem::SceneDesc scene = BuildScene(in, 0.0);
  out.rayleighStep = dem::RayleighTimeStep(scene);
  out.dt = in.dtFraction * out.rayleighStep;
  scene = BuildScene(in, (2.0 + in.touchPhase) * in.speed * out.dt);
  scene.dt = out.dt;  // explicit: the kernel takes it above 1 T_R, which the file check would refuse

  // The reduced mass and radius of one contact, for its Hertz time (set for the clump below, from
  // the world's mass of it: each of its two sphere-plane contacts carries half).
  double contactMass = SphereMass(cRadius), contactRadius = cRadius;
  if (in.kind == EImpactKind::SphereSphere) {
    const double m1 = SphereMass(cRadius * in.radiusRatio);
    contactMass = contactMass * m1 / (contactMass + m1);
    contactRadius = cRadius * in.radiusRatio / (1.0 + in.radiusRatio);
  }

  try {
    repose::CheckContacts(scene);
  } catch (const repose::InputError&) {
    out.refused = true;
  }

  const repose::WorldPtr owned = repose::CreateWorld(scene, dem::CapacityForScene(scene));
  dem::World& world = *owned;
  if (in.kind == EImpactKind::ClumpWall) contactMass = 0.5 * world.Body(0).mass;
  const double contactTime = HertzContactTime(contactMass, contactRadius, EffectiveYoung(in.shearModulus), in.speed);
  out.stepsPerContact = contactTime / out.dt;
  const std::int64_t cap = std::min<std::int64_t>(cMaxSteps, 10 + static_cast<std::int64_t>(std::max(200.0, 20.0 * out.stepsPerContact)));

  repose::Watchdog runLoop(scene, world);  // as run_scene.cpp: every cWatchdogEvery steps and at the end
  repose::Watchdog dense(scene, world);    // the same guards at every step: what a finer cadence would see
  const double startEnergy = world.KineticEnergy();
  double previous = Overlap(in, world);
  std::int64_t endStep = -1;
  for (std::int64_t step = 1; step <= cap; ++step) {
    const dem::StepStatus status = world.Step(1);
    out.steps = step;
    if (!status.Ok()) {
      out.kernelStatus = dem::Describe(status);
      break;
    }
    if (out.watchdog.empty() && step == runLoop.NextCheck()) {
      if (const auto failure = runLoop.Check(world, step)) {
        out.watchdog = failure->quantity;
        out.watchdogStep = step;
      }
    }
    if (out.watchdogDense.empty()) {
      if (const auto failure = dense.Check(world, step)) out.watchdogDense = failure->quantity;
    }
    const double overlap = Overlap(in, world);
    if (overlap > 0.0) out.touched = true;
    if (out.touched && endStep < 0) out.maxOverlapRatio = std::max(out.maxOverlapRatio, overlap / cRadius);
    if (out.touched && endStep < 0 && overlap <= 0.0 && previous > 0.0) endStep = step;
    // Two steps past the separation, so the velocities hold no half kick from the contact.
    if (endStep >= 0 && step == endStep + 2) {
      out.separated = true;
      break;
    }
    previous = overlap;
  }
  // The run loop's last check at the end of a run.
  if (out.watchdog.empty() && out.kernelStatus.empty()) {
    if (const auto failure = runLoop.Check(world, out.steps)) {
      out.watchdog = failure->quantity;
      out.watchdogStep = out.steps;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.restitution = out.separated ? SeparationSpeed(in, world) / in.speed : nan;
  out.restitutionError = std::fabs(out.restitution / in.restitution - 1.0);
  out.energyRatio = world.KineticEnergy() / startEnergy;
  out.energyCreated = !(out.energyRatio <= 1.001);  // NaN counts as created
  return out;
}

}  // namespace stability

namespace stability {

CellResult Worst(const CellResult& a, const CellResult& b) {
  const bool bWorse = !(b.restitutionError <= a.restitutionError);  // NaN (no rebound) is worst
  CellResult w = bWorse ? b : a;
  const CellResult& other = bWorse ? a : b;
  w.touched = a.touched && b.touched;
  w.separated = a.separated && b.separated;
  w.maxOverlapRatio = std::max(a.maxOverlapRatio, b.maxOverlapRatio);
  w.energyRatio = std::isnan(other.energyRatio) ? other.energyRatio : std::max(w.energyRatio, other.energyRatio);
  w.energyCreated = a.energyCreated || b.energyCreated;
  w.refused = a.refused || b.refused;
  if (w.watchdog.empty()) {
    w.watchdog = other.watchdog;
    w.watchdogStep = other.watchdogStep;
  }
  if (w.watchdogDense.empty()) w.watchdogDense = other.watchdogDense;
  if (w.kernelStatus.empty()) w.kernelStatus = other.kernelStatus;
  w.steps = std::max(a.steps, b.steps);
  return w;
}

}  // namespace stability
